#include "tracer/scene/pixel_filter.h"

#include "texture/filters/filter_options.h"

#include <algorithm>
#include <cmath>

namespace tt {
namespace {

// erf^-1 on (-1, 1): Giles's single-precision approximation (2010) as a start, then Newton steps on
// erf(x) - y, whose derivative is 2/sqrt(pi) exp(-x^2); two steps take the start's ~1e-7 to double rounding.
double erf_inverse(double y) {
  const double w0 = -std::log((1.0 - y) * (1.0 + y));
  double x;
  if (w0 < 5.0) {
    const double w = w0 - 2.5;
    double p = 2.81022636e-08;
    for (double c : {3.43273939e-07, -3.5233877e-06, -4.39150654e-06, 0.00021858087, -0.00125372503, -0.00417768164,
                     0.246640727, 1.50140941})
      p = p * w + c;
    x = p * y;
  } else {
    const double w = std::sqrt(w0) - 3.0;
    double p = -0.000200214257;
    for (double c : {0.000100950558, 0.00134934322, -0.00367342844, 0.00573950773, -0.0076224613, 0.00943887047,
                     1.00167406, 2.83297682})
      p = p * w + c;
    x = p * y;
  }
  const double two_over_sqrt_pi = 1.1283791670955126;
  for (int i = 0; i < 2; ++i) x -= (std::erf(x) - y) / (two_over_sqrt_pi * std::exp(-x * x));
  return x;
}

}  // namespace

std::string_view to_string(PixelFilter f) { return f == PixelFilter::Box ? "box" : "gaussian"; }

std::optional<PixelFilter> parse_pixel_filter(std::string_view name) {
  if (name == "box") return PixelFilter::Box;
  if (name == "gaussian") return PixelFilter::Gaussian;
  return std::nullopt;
}

double gaussian_pixel_offset(double u) {
  // The truncated Gaussian's distribution is F(t) = (1 + erf(t / (sigma sqrt 2)) / erf(R / (sigma sqrt 2))) / 2
  // on [-R, R]; solving F(t) = u gives t = sigma sqrt(2) erf^-1((2u - 1) erf(R / (sigma sqrt 2))).
  const double s2 = kGaussianPixelSigma * std::sqrt(2.0);
  const double y = (2.0 * u - 1.0) * std::erf(kGaussianPixelRadius / s2);  // |y| < 1: erf^-1 is finite
  return std::clamp(s2 * erf_inverse(y), -kGaussianPixelRadius, kGaussianPixelRadius);
}

EwaKernel ewa_kernel_for(PixelFilter f) {
  if (f == PixelFilter::Box) return {FilterOptions{}.ewa_alpha, FilterOptions{}.ewa_radius};
  const double r = kGaussianPixelRadius;
  return {r * r / (2.0 * kGaussianPixelSigma * kGaussianPixelSigma), r};
}

}  // namespace tt
