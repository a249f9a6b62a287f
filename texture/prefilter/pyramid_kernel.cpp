#include "texture/prefilter/pyramid_kernel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tt {

std::optional<PyramidKernel> parse_pyramid_kernel(std::string_view name) {
  if (name == "box") return PyramidKernel::Box;
  if (name == "tent") return PyramidKernel::Tent;
  if (name == "lanczos3") return PyramidKernel::Lanczos3;
  if (name == "kaiser") return PyramidKernel::Kaiser;
  return std::nullopt;
}

std::string_view to_string(PyramidKernel f) {
  switch (f) {
    case PyramidKernel::Box: return "box";
    case PyramidKernel::Tent: return "tent";
    case PyramidKernel::Lanczos3: return "lanczos3";
    case PyramidKernel::Kaiser: return "kaiser";
  }
  return "?";
}

namespace {

double sinc(double x) {
  if (std::abs(x) < 1e-8) return 1.0;
  const double px = std::numbers::pi * x;
  return std::sin(px) / px;
}

// Modified Bessel function of the first kind, order 0, by its power series (converges fast for x <= 10).
double bessel_i0(double x) {
  double sum = 1.0, term = 1.0, q = 0.25 * x * x;
  for (int k = 1; k < 50 && term > 1e-17 * sum; ++k) {
    term *= q / (double(k) * double(k));
    sum += term;
  }
  return sum;
}

constexpr double kKaiserBeta = 4.0;

// Integral of the kernel over [a, b] (coarse-texel units). Box and tent in closed form, so their weights
// are exact; the smooth sinc kernels by 8-point Gauss-Legendre on pieces no wider than 1/8 coarse texel,
// split at 0 and at the support ends, which is accurate to ~1e-12 for these analytic kernels.
double kernel_integral(PyramidKernel f, double a, double b) {
  const double R = pyramid_kernel_radius(f);
  a = std::max(a, -R);
  b = std::min(b, R);
  if (b <= a) return 0.0;
  switch (f) {
    case PyramidKernel::Box: return b - a;
    case PyramidKernel::Tent: {
      auto F = [](double t) { return t >= 0 ? t - 0.5 * t * t : t + 0.5 * t * t; };  // antiderivative, F(0) = 0
      return F(b) - F(a);
    }
    default: break;
  }
  static constexpr double xg[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                   0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static constexpr double wg[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                   0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  auto gauss = [&](double lo, double hi) {
    const int pieces = std::max(1, int(std::ceil((hi - lo) * 8.0)));
    const double h = (hi - lo) / pieces;
    double sum = 0.0;
    for (int p = 0; p < pieces; ++p) {
      const double mid = lo + (p + 0.5) * h;
      for (int k = 0; k < 8; ++k) sum += wg[k] * pyramid_kernel(f, mid + 0.5 * h * xg[k]);
    }
    return 0.5 * h * sum;
  };
  if (a < 0.0 && b > 0.0) return gauss(a, 0.0) + gauss(0.0, b);
  return gauss(a, b);
}

}  // namespace

double pyramid_kernel_radius(PyramidKernel f) {
  switch (f) {
    case PyramidKernel::Box: return 0.5;
    case PyramidKernel::Tent: return 1.0;
    case PyramidKernel::Lanczos3:
    case PyramidKernel::Kaiser: return 3.0;
  }
  return 0.5;
}

double pyramid_kernel(PyramidKernel f, double t) {
  const double R = pyramid_kernel_radius(f), a = std::abs(t);
  if (a >= R) return 0.0;
  switch (f) {
    case PyramidKernel::Box: return 1.0;
    case PyramidKernel::Tent: return 1.0 - a;
    case PyramidKernel::Lanczos3: return sinc(t) * sinc(t / 3.0);
    case PyramidKernel::Kaiser: {
      const double q = t / R;
      return sinc(t) * bessel_i0(kKaiserBeta * std::sqrt(1.0 - q * q)) / bessel_i0(kKaiserBeta);
    }
  }
  return 0.0;
}

std::vector<std::vector<ResampleTap>> resample_taps(PyramidKernel f, int n, int m, Wrap wrap) {
  std::vector<std::vector<ResampleTap>> taps(static_cast<size_t>(m));
  const double r = double(n) / double(m), R = pyramid_kernel_radius(f) * r;  // support in fine texels
  const bool renormalise = f == PyramidKernel::Lanczos3 || f == PyramidKernel::Kaiser;
  for (int i = 0; i < m; ++i) {
    const double c = (i + 0.5) * r;
    auto& out = taps[size_t(i)];
    double total = 0.0;
    for (int64_t s = int64_t(std::floor(c - R)); double(s) < c + R; ++s) {
      const double w = kernel_integral(f, (double(s) - c) / r, (double(s + 1) - c) / r);
      if (w == 0.0) continue;
      total += w;
      const int64_t idx = wrap_index(s, n, wrap);
      // A texel reached twice (small n, wide kernel) gets one tap with the summed weight.
      auto same = std::find_if(out.begin(), out.end(), [&](const ResampleTap& t) { return t.index == int(idx); });
      if (same != out.end())
        same->weight += w;
      else
        out.push_back({int(idx), w});
    }
    if (renormalise && total != 0.0)
      for (ResampleTap& t : out) t.weight /= total;
  }
  return taps;
}

}  // namespace tt
