#include "texture/image/checkerboard.h"

#include <algorithm>
#include <cmath>

namespace tt {

// Derivation of the box filter.
//
// In check units x = u * checks, y = v * checks, the cell parity is floor(x) + floor(y), and
// s(x) s(y) = +1 exactly when that sum is even. So the checkerboard is
//     c(x, y) = (a + b) / 2 + (a - b) / 2 * s(x) s(y),
// and because the product separates, its mean over a box [x0, x1] x [y0, y1] is
//     (a + b) / 2 + (a - b) / 2 * m(x0, x1) * m(y0, y1),   m(x0, x1) = (S(x1) - S(x0)) / (x1 - x0),
// with S the integral of s from 0. S is the triangle wave that rises 0 -> 1 on [0, 1] and falls back on
// [1, 2]: S(x) = 1 - |(x mod 2) - 1|. (Writing m = 1 - 2 f with f the fraction of the interval on odd
// cells gives the familiar (1 - 2 f_u)(1 - 2 f_v) product form.)
//
// Numerics: S(x1) - S(x0) cancels when the interval is short. The interval is first moved by an even
// integer so x0 lies in [0, 2) (S and s have period 2, so nothing changes), which keeps the width exact;
// below kPointWidth the mean is the point value at the centre, whose error is bounded by the fraction of
// the interval that crosses an edge, no worse than the rounding it replaces.

namespace {

constexpr double kPointWidth = 1e-9;  // check units; S differences carry ~1e-16 absolute error

double mod2(double x) { return x - 2.0 * std::floor(0.5 * x); }

}  // namespace

double square_wave(double x) { return mod2(x) < 1.0 ? 1.0 : -1.0; }

double square_wave_integral(double x) { return 1.0 - std::abs(mod2(x) - 1.0); }

double square_wave_mean(double x0, double x1) {
  if (x1 < x0) std::swap(x0, x1);
  const double w = x1 - x0;
  if (!std::isfinite(w)) return 0.0;  // |S| <= 1, so the mean over a width w is at most 1 / w -> 0
  const double r0 = mod2(x0);
  if (w < kPointWidth) return square_wave(r0 + 0.5 * w);
  return (square_wave_integral(r0 + w) - square_wave_integral(r0)) / w;
}

glm::dvec3 Checkerboard::value(glm::dvec2 uv) const {
  const double p = square_wave(uv.x * checks_) * square_wave(uv.y * checks_);
  return p > 0.0 ? a_ : b_;
}

glm::dvec3 Checkerboard::box_mean(glm::dvec2 lo, glm::dvec2 hi) const {
  const double k = double(checks_);
  const double m = square_wave_mean(lo.x * k, hi.x * k) * square_wave_mean(lo.y * k, hi.y * k);
  // The same as (a + b) / 2 + (a - b) / 2 * m, written as weights so a single cell (m = +-1) gives its
  // colour exactly.
  return (0.5 + 0.5 * m) * a_ + (0.5 - 0.5 * m) * b_;
}

glm::dvec3 Checkerboard::box_filtered(const Footprint& fp) const {
  glm::dvec2 uv = fp.uv;
  if (std::isnan(uv.x)) uv.x = 0.0;
  if (std::isnan(uv.y)) uv.y = 0.0;
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return 0.5 * (a_ + b_);
  glm::dvec2 half(0.5 * (std::abs(fp.dx.x) + std::abs(fp.dy.x)), 0.5 * (std::abs(fp.dx.y) + std::abs(fp.dy.y)));
  // NaN extents are missed differentials: treat them as unbounded, like infinity.
  if (std::isnan(half.x)) half.x = INFINITY;
  if (std::isnan(half.y)) half.y = INFINITY;
  return box_mean(uv - half, uv + half);
}

}  // namespace tt
