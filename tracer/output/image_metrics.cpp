#include "tracer/output/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "texture/core/error.h"

namespace tt {

namespace {

struct RgbIndex {
  int c[3];
};

RgbIndex rgb_of(const OutputImage& img) { return {{img.channel("R"), img.channel("G"), img.channel("B")}}; }

std::string channel_list(const OutputImage& img) {
  std::string s;
  for (const std::string& c : img.channels) s += (s.empty() ? "" : ",") + c;
  return s;
}

size_t pixel_count(const OutputImage& img) { return size_t(img.width) * size_t(img.height); }

// Calls f(test value, reference value, pixel index, channel 0..2) for every colour sample.
template <class F>
void for_each_rgb(const OutputImage& test, const OutputImage& ref, F&& f) {
  const RgbIndex ti = rgb_of(test), ri = rgb_of(ref);
  const size_t tn = test.channels.size(), rn = ref.channels.size();
  for (size_t i = 0, n = pixel_count(test); i < n; ++i)
    for (int c = 0; c < 3; ++c)
      f(double(test.data[i * tn + size_t(ti.c[c])]), double(ref.data[i * rn + size_t(ri.c[c])]), i, c);
}

// "Valid" separable filtering of a w x h map with a k-tap kernel: the result is (w-k+1) x (h-k+1).
std::vector<double> filter_valid(const std::vector<double>& in, int w, int h, const std::vector<double>& k) {
  const int n = int(k.size()), ow = w - n + 1, oh = h - n + 1;
  std::vector<double> rows(size_t(ow) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += k[size_t(i)] * in[size_t(y) * size_t(w) + size_t(x + i)];
      rows[size_t(y) * size_t(ow) + size_t(x)] = s;
    }
  std::vector<double> out(size_t(ow) * size_t(oh));
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += k[size_t(i)] * rows[size_t(y + i) * size_t(ow) + size_t(x)];
      out[size_t(y) * size_t(ow) + size_t(x)] = s;
    }
  return out;
}

}  // namespace

void check_comparable(const OutputImage& test, const OutputImage& ref, const std::string& test_name,
                      const std::string& ref_name) {
  if (test.width != ref.width || test.height != ref.height)
    throw Error("cannot compare images of different sizes: " + test_name + " is " + std::to_string(test.width) + " x " +
                std::to_string(test.height) + ", " + ref_name + " is " + std::to_string(ref.width) + " x " +
                std::to_string(ref.height));
  const std::set<std::string> a(test.channels.begin(), test.channels.end()),
      b(ref.channels.begin(), ref.channels.end());
  if (a != b)
    throw Error("cannot compare images with different channels: " + test_name + " has " + channel_list(test) + ", " +
                ref_name + " has " + channel_list(ref));
  for (const char* c : {"R", "G", "B"})
    if (test.channel(c) < 0)
      throw Error("cannot compare " + test_name + " and " + ref_name + ": no channel " + c + " (channels " +
                  channel_list(test) + "; the metrics need R, G and B)");
  if (test.width <= 0 || test.height <= 0) throw Error("cannot compare empty images " + test_name + ", " + ref_name);
}

OutputImage crop_image(const OutputImage& img, const PixelRect& r) {
  if (r.w <= 0 || r.h <= 0 || r.x < 0 || r.y < 0 || r.x + r.w > img.width || r.y + r.h > img.height)
    throw Error("crop " + std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.w) + "," +
                std::to_string(r.h) + " is not a non-empty rectangle inside the " + std::to_string(img.width) + " x " +
                std::to_string(img.height) + " image");
  OutputImage out = make_output_image(r.w, r.h, img.channels);
  const size_t nc = img.channels.size();
  for (int y = 0; y < r.h; ++y) std::copy_n(img.pixel(r.x, r.y + y), size_t(r.w) * nc, out.pixel(0, y));
  return out;
}

double mse_rgb(const OutputImage& test, const OutputImage& ref) {
  double sum = 0.0;
  for_each_rgb(test, ref, [&](double t, double r, size_t, int) { sum += (t - r) * (t - r); });
  return sum / (3.0 * double(pixel_count(test)));
}

std::optional<double> psnr_from_mse(double mse, double peak) {
  if (mse <= 0.0) return std::nullopt;
  return 10.0 * std::log10(peak * peak / mse);
}

double rel_mse_rgb(const OutputImage& test, const OutputImage& ref, double epsilon) {
  double sum = 0.0;
  for_each_rgb(test, ref, [&](double t, double r, size_t, int) { sum += (t - r) * (t - r) / (r * r + epsilon); });
  return sum / (3.0 * double(pixel_count(test)));
}

MaxError max_abs_error_rgb(const OutputImage& test, const OutputImage& ref) {
  MaxError m;
  for_each_rgb(test, ref, [&](double t, double r, size_t i, int c) {
    const double e = std::abs(t - r);
    if (e > m.value) m = {e, int(i % size_t(test.width)), int(i / size_t(test.width)), c};
  });
  return m;
}

std::vector<double> luminance(const OutputImage& img) {
  const RgbIndex k = rgb_of(img);
  std::vector<double> y(pixel_count(img));
  for (size_t i = 0; i < y.size(); ++i) {
    const float* p = img.data.data() + i * img.channels.size();
    y[i] = 0.2126 * p[k.c[0]] + 0.7152 * p[k.c[1]] + 0.0722 * p[k.c[2]];
  }
  return y;
}

std::vector<double> ssim_gaussian_1d() {
  std::vector<double> g(kSsimWindow);
  double sum = 0.0;
  for (int i = 0; i < kSsimWindow; ++i) {
    const double d = i - (kSsimWindow - 1) / 2;
    sum += g[size_t(i)] = std::exp(-d * d / (2.0 * kSsimSigma * kSsimSigma));
  }
  for (double& v : g) v /= sum;
  return g;
}

std::optional<double> ssim_luminance(const OutputImage& test, const OutputImage& ref) {
  const int w = test.width, h = test.height;
  if (w < kSsimWindow || h < kSsimWindow) return std::nullopt;
  const std::vector<double> x = luminance(test), y = luminance(ref);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const std::vector<double> g = ssim_gaussian_1d();
  const std::vector<double> mx = filter_valid(x, w, h, g), my = filter_valid(y, w, h, g);
  const std::vector<double> exx = filter_valid(xx, w, h, g), eyy = filter_valid(yy, w, h, g),
                            exy = filter_valid(xy, w, h, g);
  const double c1 = (kSsimK1 * kSsimRange) * (kSsimK1 * kSsimRange);
  const double c2 = (kSsimK2 * kSsimRange) * (kSsimK2 * kSsimRange);
  double sum = 0.0;
  for (size_t i = 0; i < mx.size(); ++i) {
    // Written so that identical inputs give numerator == denominator bit for bit (2a is a + a exactly),
    // hence SSIM exactly 1.
    const double mxy = mx[i] * my[i];
    const double vx = exx[i] - mx[i] * mx[i], vy = eyy[i] - my[i] * my[i], cxy = exy[i] - mxy;
    const double num = (mxy + mxy + c1) * (cxy + cxy + c2);
    const double den = (mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2);
    sum += num / den;
  }
  return sum / double(mx.size());
}

std::vector<float> abs_error_map(const OutputImage& test, const OutputImage& ref) {
  std::vector<float> map(pixel_count(test), 0.0f);
  for_each_rgb(test, ref,
               [&](double t, double r, size_t i, int) { map[i] = std::max(map[i], float(std::abs(t - r))); });
  return map;
}

ImageComparison compare_images(const OutputImage& test, const OutputImage& ref) {
  check_comparable(test, ref, "the test image", "the reference");
  ImageComparison c;
  c.width = test.width;
  c.height = test.height;
  c.mse = mse_rgb(test, ref);
  c.rmse = std::sqrt(c.mse);
  c.psnr_db = psnr_from_mse(c.mse);
  c.ssim = ssim_luminance(test, ref);
  c.rel_mse = rel_mse_rgb(test, ref);
  c.max_error = max_abs_error_rgb(test, ref);
  return c;
}

}  // namespace tt
