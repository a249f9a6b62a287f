#pragma once
// The footprint's ellipse in level-0 texels: the singular values and major direction of J.
//
// M = diag(W, H) * J maps a pixel step to texels; the pixel's pre-image ellipse is M applied to the unit
// disc. Its semi-axes are the singular values s1 >= s2 of M and the major axis points along the first
// left singular vector. The anisotropic filters use these rather than the parallelogram's edge lengths
// |M dx| and |M dy| because the edges are not the ellipse's axes once J shears: dx and dy nearly parallel
// give two long edges (ratio ~1) around a needle of tiny area, where s2 = |det M| / s1 is tiny and the
// ratio large. Singular values are also invariant under rotation of the footprint, which the level
// choice must be. (s1 is the length of the longest pixel-step image, so for J = R * diag(a, b) the two
// readings agree: s1 = a, s2 = b.)
//
// Closed form from M M^T = [a b; b c]: s1^2 = (a + c) / 2 + sqrt(((a - c) / 2)^2 + b^2). s2 is taken as
// |det M| / s1, not from the difference formula, which cancels catastrophically for thin ellipses.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/vec2.hpp>

#include "texture/core/footprint.h"

namespace tt {

struct FootprintAxes {
  double major = 0.0;              // s1, level-0 texels; +inf when J is NaN or infinite
  double minor = 0.0;              // s2 <= s1
  double major2 = 0.0;             // s1^2 (the larger eigenvalue of M M^T, before its square root)
  double det = 0.0;                // |det M| = s1 s2
  glm::dvec2 major_dir{1.0, 0.0};  // unit vector in texel space (x right, y down the rows)
  bool finite() const { return std::isfinite(major); }
};

// |(x, y)|: sqrt(x^2 + y^2) where the squares neither overflow nor underflow (within 1 ulp of hypot, at a
// fraction of its cost: hypot scales its arguments in a library call), 0 for (0, 0), std::hypot elsewhere.
inline double axes_hypot(double x, double y) {
  const double s = x * x + y * y;
  if (s > 1e-290 && s < 1e290) return std::sqrt(s);
  return x == 0.0 && y == 0.0 ? 0.0 : std::hypot(x, y);  // square footprints have both 0
}

inline FootprintAxes footprint_axes(const Footprint& fp, int w, int h) {
  const double m00 = fp.dx.x * w, m01 = fp.dy.x * w;  // rows of M: u in texels, v in texels
  const double m10 = fp.dx.y * h, m11 = fp.dy.y * h;
  const double a = m00 * m00 + m01 * m01, c = m10 * m10 + m11 * m11, b = m00 * m10 + m01 * m11;
  FootprintAxes r;
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) {
    r.major = r.minor = std::numeric_limits<double>::infinity();
    return r;
  }
  const double half_diff = 0.5 * (a - c);
  const double root = axes_hypot(half_diff, b);
  const double l1 = 0.5 * (a + c) + root;
  r.major = std::sqrt(l1);
  r.major2 = l1;
  if (!(r.major > 0.0)) return r;  // J = 0
  r.det = std::abs(m00 * m11 - m01 * m10);
  r.minor = std::min(r.major, r.det / r.major);
  // Eigenvector of M M^T for l1, from whichever row of (M M^T - l1 I) is better conditioned.
  glm::dvec2 v = a >= c ? glm::dvec2(l1 - c, b) : glm::dvec2(b, l1 - a);
  const double len = axes_hypot(v.x, v.y);
  r.major_dir = len > 0.0 ? v / len : glm::dvec2(1.0, 0.0);
  return r;
}

}  // namespace tt
