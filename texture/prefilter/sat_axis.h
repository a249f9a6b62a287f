#pragma once
// One axis of a summed-area lookup: the prefix integrals of a wrapped, piecewise-constant row of texels
// written as linear combinations of the table's entries at integer nodes.
//
// A row of n texels v_0 .. v_{n-1}, texel i covering [i, i+1) (texel units, texel-boundary origin), is the
// piecewise-constant function f. Its prefix integrals at the integer nodes are the tables:
//   P1(i) = sum_{k<i} v_k                        (first order, the summed-area table)
//   P2(i) = integral_0^i P1 = P2(i-1) + P1(i-1) + v_{i-1} / 2   (second order, Heckbert 1986)
// Between nodes, with x = i + t: P1(x) = P1(i) + t v_i and P2(x) = P2(i) + t P1(i) + t^2/2 v_i, where
// v_i = P1(i+1) - P1(i): exact for piecewise-constant texels, so boxes with fractional edges are exact.
//
// Outside [0, n] the wrap mode extends f, and the prefix of the extended f (P1e, P2e, with P(0) = 0 and
// negative x meaning minus the integral from x to 0) is again a short combination of table entries:
//   repeat  x = q n + r:   P1e = q P1(n) + P1(r)
//                          P2e = (n q (q-1) / 2 + q r) P1(n) + q P2(n) + P2(r)
//   mirror  period 2n, x = 2 n q + r; P1m(s) = 2 P1(n) - P1(2n - s) and P2m(s) = 2 (s - n) P1(n)
//           + P2(2n - s) for s in (n, 2n]:  P1e = 2q P1(n) + P1m(r),  P2e = (2 n q^2 + 2 q r) P1(n) + P2m(r)
//   clamp   x < 0: P1e = x v_0, P2e = x^2/2 v_0;  x = n + d > n: P1e = P1(n) + d v_{n-1},
//           P2e = P2(n) + d P1(n) + d^2/2 v_{n-1}
//   black   x < 0: 0;  x = n + d > n: P1e = P1(n), P2e = P2(n) + d P1(n)
// Whole periods are counted by their coefficient, never looped over, so a box a billion texels wide costs
// what a one-texel box costs. Each formula holds for every integer q (checked against brute force).
#include <algorithm>
#include <array>
#include <cmath>

#include "texture/core/wrap.h"

namespace tt {

struct AxisTerm {
  int order;  // 1: P1, 2: P2
  int index;  // node 0 .. n
  double coeff;
};

// sum of coeff * P_order(index): a linear functional of one axis's tables.
class AxisFunctional {
 public:
  void add(int order, int index, double coeff) {
    if (coeff != 0.0) terms_[size_++] = {order, index, coeff};
  }
  const AxisTerm* begin() const { return terms_.data(); }
  const AxisTerm* end() const { return terms_.data() + size_; }
  int size() const { return size_; }

 private:
  std::array<AxisTerm, 24> terms_{};  // at most 3 prefix evaluations of <= 6 terms each
  int size_ = 0;
};

namespace sat_detail {

// P1 at x in [0, n] by linear interpolation of the nodes (exact for piecewise-constant texels).
inline void inside1(AxisFunctional& f, double x, int n, double sign) {
  const int i = std::clamp(int(std::floor(x)), 0, n - 1);
  const double t = std::clamp(x - i, 0.0, 1.0);
  f.add(1, i, sign * (1.0 - t));
  f.add(1, i + 1, sign * t);
}

// P2 at x in [0, n]: P2(i) + t P1(i) + t^2/2 (P1(i+1) - P1(i)).
inline void inside2(AxisFunctional& f, double x, int n, double sign) {
  const int i = std::clamp(int(std::floor(x)), 0, n - 1);
  const double t = std::clamp(x - i, 0.0, 1.0);
  f.add(2, i, sign);
  f.add(1, i, sign * (t - 0.5 * t * t));
  f.add(1, i + 1, sign * 0.5 * t * t);
}

}  // namespace sat_detail

// Adds sign * P1e(x) for an axis of n texels under wrap w.
inline void add_prefix1(AxisFunctional& f, double x, int n, Wrap w, double sign) {
  using namespace sat_detail;
  switch (w) {
    case Wrap::Repeat: {
      const double q = std::floor(x / n);
      f.add(1, n, sign * q);
      inside1(f, x - q * n, n, sign);
      return;
    }
    case Wrap::Mirror: {
      const double q = std::floor(x / (2.0 * n));
      const double r = std::clamp(x - q * 2.0 * n, 0.0, 2.0 * n);
      f.add(1, n, sign * 2.0 * q);
      if (r <= n) {
        inside1(f, r, n, sign);
      } else {
        f.add(1, n, sign * 2.0);
        inside1(f, 2.0 * n - r, n, -sign);
      }
      return;
    }
    case Wrap::Clamp:
      if (x < 0.0) {
        f.add(1, 1, sign * x);  // x * v_0, v_0 = P1(1) - P1(0) = P1(1)
      } else if (x > n) {
        const double d = x - n;
        f.add(1, n, sign * (1.0 + d));
        f.add(1, n - 1, -sign * d);
      } else {
        inside1(f, x, n, sign);
      }
      return;
    case Wrap::Black: inside1(f, std::clamp(x, 0.0, double(n)), n, sign); return;
  }
}

// Adds sign * P2e(x) for an axis of n texels under wrap w.
inline void add_prefix2(AxisFunctional& f, double x, int n, Wrap w, double sign) {
  using namespace sat_detail;
  switch (w) {
    case Wrap::Repeat: {
      const double q = std::floor(x / n), r = std::clamp(x - q * n, 0.0, double(n));
      f.add(1, n, sign * (n * q * (q - 1.0) * 0.5 + q * r));
      f.add(2, n, sign * q);
      inside2(f, r, n, sign);
      return;
    }
    case Wrap::Mirror: {
      const double q = std::floor(x / (2.0 * n));
      const double r = std::clamp(x - q * 2.0 * n, 0.0, 2.0 * n);
      f.add(1, n, sign * (2.0 * n * q * q + 2.0 * q * r));
      if (r <= n) {
        inside2(f, r, n, sign);
      } else {
        f.add(1, n, sign * 2.0 * (r - n));
        inside2(f, 2.0 * n - r, n, sign);
      }
      return;
    }
    case Wrap::Clamp:
      if (x < 0.0) {
        f.add(1, 1, sign * 0.5 * x * x);
      } else if (x > n) {
        const double d = x - n;
        f.add(2, n, sign);
        f.add(1, n, sign * (d + 0.5 * d * d));
        f.add(1, n - 1, -sign * 0.5 * d * d);
      } else {
        inside2(f, x, n, sign);
      }
      return;
    case Wrap::Black:
      if (x < 0.0) return;
      if (x > n) {
        f.add(2, n, sign);
        f.add(1, n, sign * (x - n));
      } else {
        inside2(f, x, n, sign);
      }
      return;
  }
}

}  // namespace tt
