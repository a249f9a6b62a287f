#pragma once
// Wrap modes, per axis: what a texel index outside [0, n) reads.
//   repeat: the texture tiles the plane;   clamp: the edge texel extends;
//   mirror: every other period is flipped; black: transparent black (0,0,0,0) outside.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

namespace tt {

enum class Wrap { Repeat, Clamp, Mirror, Black };

struct WrapMode {
  Wrap u = Wrap::Repeat;
  Wrap v = Wrap::Repeat;
};

std::optional<Wrap> parse_wrap(std::string_view name);  // "repeat" | "clamp" | "mirror" | "black"
std::string_view to_string(Wrap w);

// Maps texel index i of an axis of n texels into [0, n); returns -1 for Black outside the texture.
inline int64_t wrap_index(int64_t i, int64_t n, Wrap w) {
  if (i >= 0 && i < n) return i;
  switch (w) {
    case Wrap::Repeat: {
      int64_t r = i % n;
      return r < 0 ? r + n : r;
    }
    case Wrap::Clamp: return i < 0 ? 0 : n - 1;
    case Wrap::Mirror: {
      int64_t p = i % (2 * n);
      if (p < 0) p += 2 * n;
      return p < n ? p : 2 * n - 1 - p;
    }
    case Wrap::Black: return -1;
  }
  return -1;
}

// std::floor, the same value (signed zeros included) for every double: the baseline x86-64 build has no
// SSE4.1 rounding instruction, so std::floor expands to a long sequence; below 2^52 in magnitude a
// truncation to int64 and one comparison give it.
inline double floor_exact(double x) {
  if (!(std::abs(x) < 4503599627370496.0)) return std::floor(x);  // integers already, inf, NaN
  const double t = double(int64_t(x));                            // towards zero
  return t > x ? t - 1.0 : std::copysign(t, x);                   // copysign: floor(-0.0) is -0.0
}

// Brings a texture coordinate into a range where texel arithmetic cannot overflow, without changing
// what it reads: repeat is periodic in 1, mirror in 2, clamp and black read nothing new beyond [-1, 2].
// NaN becomes 0, so a broken coordinate reads a real texel instead of poisoning the result.
inline double reduce_coordinate(double u, Wrap w) {
  if (!std::isfinite(u)) {
    if (std::isnan(u)) return 0.0;
    return w == Wrap::Black ? -1.0 : (u > 0 ? 1.0 : 0.0);
  }
  switch (w) {
    case Wrap::Repeat: return u - floor_exact(u);
    case Wrap::Mirror: return u - 2.0 * floor_exact(0.5 * u);
    case Wrap::Clamp:
    case Wrap::Black: return u < -1.0 ? -1.0 : (u > 2.0 ? 2.0 : u);
  }
  return u;
}

}  // namespace tt
