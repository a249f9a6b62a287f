#pragma once
// Brute-force filtering of a wrapped, piecewise-constant texture (texel (i, j) covers [i, i+1) x [j, j+1)
// in texel units): every texel the filter touches, looped over, in double. The ground truth the
// summed-area tables are held to.
#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include "texture/image/image.h"

namespace tt::test {

struct BruteResult {
  glm::dvec4 mean{0.0};
  glm::dvec4 mass{0.0};  // the same weights applied to |texel|: the scale an error is relative to
};

// Separable filter: `weight_x(i)` is the filter's integral over [i, i+1) along x (likewise y), already
// normalised so the weights of an unbounded constant texture sum to 1. Cells i0 <= i < i1, j0 <= j < j1.
inline BruteResult brute_filter(const Image& img, WrapMode wrap, int64_t i0, int64_t i1, int64_t j0, int64_t j1,
                                const std::function<double(int64_t)>& weight_x,
                                const std::function<double(int64_t)>& weight_y) {
  BruteResult r;
  for (int64_t j = j0; j < j1; ++j) {
    const double wy = weight_y(j);
    if (wy == 0.0) continue;
    for (int64_t i = i0; i < i1; ++i) {
      const double w = weight_x(i) * wy;
      if (w == 0.0) continue;
      const glm::dvec4 v(img.fetch(i, j, wrap));
      r.mean += w * v;
      r.mass += w * glm::abs(v);
    }
  }
  return r;
}

// The box [x1, x2] x [y1, y2]: weights overlap / extent.
inline BruteResult brute_box(const Image& img, WrapMode wrap, double x1, double x2, double y1, double y2) {
  auto overlap = [](double a, double b) {
    return [a, b](int64_t i) { return std::max(0.0, std::min(b, double(i + 1)) - std::max(a, double(i))) / (b - a); };
  };
  return brute_filter(img, wrap, int64_t(std::floor(x1)), int64_t(std::ceil(x2)), int64_t(std::floor(y1)),
                      int64_t(std::ceil(y2)), overlap(x1, x2), overlap(y1, y2));
}

// The tent (h - |t - c|) / h^2 per axis: weights are differences of its antiderivative.
inline BruteResult brute_tent(const Image& img, WrapMode wrap, double cx, double hx, double cy, double hy) {
  auto tent = [](double c, double h) {
    auto K = [c, h](double t) {  // integral of the tent from -inf to t
      const double s = t - c;
      if (s <= -h) return 0.0;
      if (s <= 0.0) return (s + h) * (s + h) / (2 * h * h);
      if (s <= h) return 1.0 - (h - s) * (h - s) / (2 * h * h);
      return 1.0;
    };
    return [K](int64_t i) { return K(double(i + 1)) - K(double(i)); };
  };
  return brute_filter(img, wrap, int64_t(std::floor(cx - hx)), int64_t(std::ceil(cx + hx)),
                      int64_t(std::floor(cy - hy)), int64_t(std::ceil(cy + hy)), tent(cx, hx), tent(cy, hy));
}

}  // namespace tt::test
