// Image metrics: known values of RMSE, PSNR, relMSE, the worst pixel, and SSIM against both a derived
// value and a second, direct computation.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "texture/core/error.h"
#include "tracer/output/image_metrics.h"

namespace tt {
namespace {

OutputImage random_rgb(int w, int h, unsigned seed, std::vector<std::string> channels = {"R", "G", "B"}) {
  OutputImage img = make_output_image(w, h, std::move(channels));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : img.data) v = u(rng);
  return img;
}

// Values k/1024: a binary fraction plus 1/16 is exact in float, so the offset is exactly d.
OutputImage dyadic_rgb(int w, int h) {
  OutputImage img = make_output_image(w, h, {"R", "G", "B"});
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = float((i * 37) % 512) / 1024.0f;
  return img;
}

TEST(ImageMetrics, ConstantOffsetGivesRmseDAndPsnrMinus20Log10D) {
  const OutputImage ref = dyadic_rgb(32, 24);
  for (double d : {1.0 / 16.0, -1.0 / 256.0}) {
    OutputImage test = ref;
    for (float& v : test.data) v += float(d);
    const ImageComparison c = compare_images(test, ref);
    // Every difference is exactly d, so MSE = d^2 up to the rounding of one sum of equal terms and one
    // division (relative 1e-15); PSNR = 10 log10(1/d^2) = -20 log10|d| to within 1e-12 dB.
    EXPECT_NEAR(c.rmse, std::abs(d), 1e-15);
    ASSERT_TRUE(c.psnr_db.has_value());
    EXPECT_NEAR(*c.psnr_db, -20.0 * std::log10(std::abs(d)), 1e-12);
    EXPECT_EQ(c.max_error.value, std::abs(d));
  }
}

TEST(ImageMetrics, IdenticalImagesHaveZeroErrorInfinitePsnrAndSsimExactlyOne) {
  const OutputImage a = random_rgb(40, 30, 5);
  const ImageComparison c = compare_images(a, a);
  EXPECT_EQ(c.mse, 0.0);
  EXPECT_EQ(c.rmse, 0.0);
  EXPECT_EQ(c.rel_mse, 0.0);
  EXPECT_FALSE(c.psnr_db.has_value());
  ASSERT_TRUE(c.ssim.has_value());
  EXPECT_EQ(*c.ssim, 1.0);  // exact by construction: numerator and denominator are the same expression
  EXPECT_EQ(c.max_error.value, 0.0);
}

TEST(ImageMetrics, RmseOfASingleChangedSample) {
  const OutputImage ref = make_output_image(4, 4, {"R", "G", "B"}, 0.25f);
  OutputImage test = ref;
  test.pixel(2, 1)[1] = 0.75f;
  // One of 4*4*3 = 48 samples is off by 0.5: MSE = 0.25 / 48.
  EXPECT_NEAR(mse_rgb(test, ref), 0.25 / 48.0, 1e-17);
  EXPECT_NEAR(compare_images(test, ref).rmse, 0.5 / std::sqrt(48.0), 1e-16);
}

TEST(ImageMetrics, MetricsIgnoreChannelsOtherThanRgbAndTheirOrder) {
  OutputImage ref = make_output_image(3, 3, {"depth", "B", "A", "G", "R"}, 0.5f);
  OutputImage test = make_output_image(3, 3, {"R", "G", "B", "A", "depth"}, 0.5f);
  test.pixel(0, 0)[3] = 0.0f;    // alpha differs: not a colour error
  test.pixel(0, 0)[4] = 100.0f;  // depth differs: not a colour error
  test.pixel(1, 2)[2] = 0.625f;  // B is off by 1/8
  const ImageComparison c = compare_images(test, ref);
  EXPECT_NEAR(c.mse, (0.125 * 0.125) / 27.0, 1e-18);
  EXPECT_EQ(c.max_error.value, 0.125);
  EXPECT_EQ(c.max_error.x, 1);
  EXPECT_EQ(c.max_error.y, 2);
  EXPECT_EQ(c.max_error.channel, 2);
}

TEST(ImageMetrics, RelativeMseDividesByReferenceSquaredPlusEpsilon) {
  const OutputImage ref = make_output_image(2, 2, {"R", "G", "B"}, 0.1f);
  const OutputImage test = make_output_image(2, 2, {"R", "G", "B"}, 0.2f);
  const double r = double(0.1f), t = double(0.2f);
  // Every sample the same, so the mean is the one term: (t - r)^2 / (r^2 + 0.01) ~ 0.5.
  EXPECT_NEAR(rel_mse_rgb(test, ref), (t - r) * (t - r) / (r * r + 0.01), 1e-15);
  EXPECT_NEAR(rel_mse_rgb(test, ref, 0.0), (t - r) * (t - r) / (r * r), 1e-15);
}

TEST(ImageMetrics, LargestErrorIsTheFirstWorstPixelInScanOrder) {
  const OutputImage ref = make_output_image(8, 5, {"R", "G", "B"}, 0.0f);
  OutputImage test = ref;
  test.pixel(5, 2)[0] = 0.25f;
  test.pixel(6, 3)[1] = -0.75f;  // same magnitude, later in its row: not reported
  test.pixel(1, 3)[2] = 0.75f;
  test.pixel(7, 4)[2] = 0.5f;
  const MaxError m = max_abs_error_rgb(test, ref);
  EXPECT_EQ(m.value, 0.75);
  EXPECT_EQ(m.x, 1);
  EXPECT_EQ(m.y, 3);
  EXPECT_EQ(m.channel, 2);
  const std::vector<float> map = abs_error_map(test, ref);
  EXPECT_EQ(map[3 * 8 + 6], 0.75f);
  EXPECT_EQ(map[2 * 8 + 5], 0.25f);
  EXPECT_EQ(map[0], 0.0f);
}

// SSIM straight from the definition, window by window: means and (co)variances as weighted sums of
// deviations (two-pass, not E[x^2] - mu^2), with the 2-D Gaussian built and normalised on its own.
double direct_ssim(const OutputImage& a, const OutputImage& b) {
  auto lum = [](const OutputImage& img, int x, int y) {
    const float* p = img.pixel(x, y);
    return 0.2126 * p[img.channel("R")] + 0.7152 * p[img.channel("G")] + 0.0722 * p[img.channel("B")];
  };
  double w[11][11], wsum = 0.0;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 11; ++i) wsum += w[j][i] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2 * 1.5 * 1.5));
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double total = 0.0;
  int count = 0;
  for (int y0 = 0; y0 + 11 <= a.height; ++y0)
    for (int x0 = 0; x0 + 11 <= a.width; ++x0) {
      double mx = 0, my = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          mx += w[j][i] / wsum * lum(a, x0 + i, y0 + j);
          my += w[j][i] / wsum * lum(b, x0 + i, y0 + j);
        }
      double vx = 0, vy = 0, cxy = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          const double dx = lum(a, x0 + i, y0 + j) - mx, dy = lum(b, x0 + i, y0 + j) - my;
          vx += w[j][i] / wsum * dx * dx;
          vy += w[j][i] / wsum * dy * dy;
          cxy += w[j][i] / wsum * dx * dy;
        }
      total += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  return total / count;
}

TEST(ImageMetrics, SsimAgreesWithADirectWindowByWindowComputation) {
  const OutputImage a = random_rgb(23, 17, 11);
  OutputImage b = a;
  std::mt19937 rng(12);
  std::normal_distribution<float> n(0.0f, 0.1f);
  for (float& v : b.data) v = v * 0.8f + 0.1f + n(rng);
  const std::optional<double> s = ssim_luminance(b, a);
  ASSERT_TRUE(s.has_value());
  const double expected = direct_ssim(b, a);
  EXPECT_LT(expected, 0.95);  // the pair really differs, so agreement is not trivial
  // Same quantity, different algebra (one-pass vs two-pass variances): doubles of values in [0, 1]
  // agree to ~1e-14; 1e-10 leaves room and still catches any wrong weight or constant.
  EXPECT_NEAR(*s, expected, 1e-10);
}

TEST(ImageMetrics, SsimOfAConstantImagePlusGaussianNoiseMatchesTheDerivedValue) {
  // x = constant c, y = c + noise with independent N(0, s^2) in R, G and B. Then on luminance:
  //   noise variance sY^2 = s^2 (0.2126^2 + 0.7152^2 + 0.0722^2);
  //   sigma_x = sigma_xy = 0, and the windowed variance of y has mean sY^2 (1 - sum w^2) (weights sum to 1);
  //   the mean term is 1 - O(sY^2 sum w^2 / c^2) ~ 1 - 1e-5.
  // So SSIM ~ C2 / (C2 + sY^2 (1 - sum w^2)) = 0.9432. The ratio of means differs from the mean of the
  // ratio by C2 Var(V) / (E V + C2)^3 ~ 2e-4 (Var(V) ~ 2 sY^4 sum w^2), and the average over 246^2 windows
  // with a fixed seed lands within ~5e-4 (one standard deviation). Tolerance 2e-3.
  const int n = 256;
  const float c = 0.5f, s = 0.01f;
  const OutputImage x = make_output_image(n, n, {"R", "G", "B"}, c);
  OutputImage y = x;
  std::mt19937 rng(99);
  std::normal_distribution<float> noise(0.0f, s);
  for (float& v : y.data) v += noise(rng);
  double sum_w2 = 0.0;
  for (double g : ssim_gaussian_1d()) sum_w2 += g * g;
  sum_w2 *= sum_w2;  // the 2-D window is separable: sum of squares is the 1-D one squared
  const double s_y2 = double(s) * s * (0.2126 * 0.2126 + 0.7152 * 0.7152 + 0.0722 * 0.0722);
  const double c2 = 0.03 * 0.03;
  const double expected = c2 / (c2 + s_y2 * (1.0 - sum_w2));
  const std::optional<double> ssim = ssim_luminance(y, x);
  ASSERT_TRUE(ssim.has_value());
  EXPECT_NEAR(*ssim, expected, 2e-3);
  EXPECT_NEAR(expected, 0.9432, 1e-3);  // the hand calculation above
}

TEST(ImageMetrics, SsimNeedsAFullWindow) {
  const OutputImage small = random_rgb(10, 40, 1);
  EXPECT_FALSE(ssim_luminance(small, small).has_value());
  const OutputImage just = random_rgb(11, 11, 1);
  ASSERT_TRUE(ssim_luminance(just, just).has_value());
  EXPECT_EQ(*ssim_luminance(just, just), 1.0);
}

TEST(ImageMetrics, GaussianWindowIsNormalisedAndSymmetric) {
  const std::vector<double> g = ssim_gaussian_1d();
  ASSERT_EQ(g.size(), 11u);
  double sum = 0.0;
  for (double v : g) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g[size_t(i)], g[size_t(10 - i)]);
  // Neighbouring taps of a sigma-1.5 Gaussian differ by exp(-1/4.5) between the centre and its neighbour.
  EXPECT_NEAR(g[4] / g[5], std::exp(-1.0 / 4.5), 1e-15);
}

TEST(ImageMetrics, IncomparableImagesAreClearErrors) {
  const OutputImage a = random_rgb(4, 4, 1);
  try {
    check_comparable(a, random_rgb(4, 5, 1), "a.exr", "b.exr");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("different sizes"), std::string::npos) << m;
    EXPECT_NE(m.find("a.exr is 4 x 4"), std::string::npos) << m;
    EXPECT_NE(m.find("b.exr is 4 x 5"), std::string::npos) << m;
  }
  try {
    check_comparable(a, random_rgb(4, 4, 1, {"R", "G", "B", "A"}), "a.exr", "b.exr");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("R,G,B,A"), std::string::npos) << e.what();
  }
  const OutputImage grey = random_rgb(4, 4, 1, {"Y"});
  EXPECT_THROW(check_comparable(grey, grey, "g", "g"), Error);
  EXPECT_THROW(compare_images(a, random_rgb(5, 4, 1)), Error);
}

TEST(ImageMetrics, CropCopiesTheRectangleAndRejectsOnesOutside) {
  const OutputImage a = random_rgb(6, 5, 3);
  const OutputImage c = crop_image(a, {2, 1, 3, 4});
  ASSERT_EQ(c.width, 3);
  ASSERT_EQ(c.height, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 3; ++x)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(c.pixel(x, y)[k], a.pixel(x + 2, y + 1)[k]);
  EXPECT_THROW(crop_image(a, {4, 0, 3, 1}), Error);
  EXPECT_THROW(crop_image(a, {0, 0, 0, 1}), Error);
  EXPECT_THROW(crop_image(a, {-1, 0, 2, 2}), Error);
}

}  // namespace
}  // namespace tt
