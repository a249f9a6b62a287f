#pragma once
// Level of detail: which pyramid level a footprint asks for.
//
// The footprint's width in level-0 texels is the longer of its two axes, |J dx| and |J dy|, each scaled
// by the level-0 size (du * W, dv * H). The continuous level is lod = log2(width): a footprint one texel
// wide reads level 0, two texels wide level 1. A 256^2 texture covering 40 x 40 pixels has width 6.4 and
// lod 2.678, which blends the 64^2 and 32^2 levels with weight 0.678 on 32^2.
//
// Degenerate widths: 0 gives lod = -inf (magnification: level 0); NaN or inf give lod = +inf (the
// coarsest level, the texture's average: NaN differentials come from grazing or overflowed rays, where
// the footprint is enormous, and the average is the only answer that cannot alias).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "texture/core/footprint.h"
#include "texture/core/log2_table.h"

namespace tt {

// Length of one footprint axis in level-0 texels.
inline double axis_texels(glm::dvec2 axis, int w, int h) { return glm::length(axis * glm::dvec2(w, h)); }

// The footprint's width in level-0 texels: the longer axis. NaN is mapped to +inf.
inline double footprint_width_texels(const Footprint& fp, int w, int h) {
  double a = axis_texels(fp.dx, w, h), b = axis_texels(fp.dy, w, h);
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<double>::infinity();
  return a > b ? a : b;
}

inline double lod_from_width(double width_texels) {
  if (std::isnan(width_texels)) return std::numeric_limits<double>::infinity();
  return std::log2(width_texels);  // log2(0) = -inf, log2(inf) = inf
}

// log2 of a positive normal double without libm and without a division, by the operations of the batch
// kernels' log2 (texture/filters/simd/trilinear_kernel.inc, log2_normal) in their order, from the constants of
// texture/core/log2_table.h: x = 2^e m, m in [1, 2); c_i the table's point nearest m, r = m (1 / c_i) - 1,
// |r| <= 2^-8; log2 x = (log2 c_i + e) + r p(r), p the series of log2(1 + r) / r through r^6, summed by
// Estrin's scheme. Within 2^-50 (|log2 x| + 1) of log2(x) (tests/texture/filters/trilinear_test.cpp has the
// error budget), exact at powers of two; what it buys is that a scalar lookup and a batched one choose
// the same level and weight to the bit, and that neither waits on a division before its address.
// Always inlined, as footprint_lod below: each caller compiles its own copy under its own floating-point
// flags, so no unit's copy (a -march=native build may contract it into FMAs) stands in for
// basic_filters.cpp's, which is built with -ffp-contract=off like the kernels. Its body is in an .inc of
// its own, which texture/filters/simd/fast_read_avx2.cpp includes too, inside an anonymous namespace.
#include "texture/core/log2_normal.inc"

// log2 of any double: log2_normal for the positive normal finite ones, std::log2 (libm) for the rest
// (0, subnormals, inf, NaN, negatives).
[[gnu::always_inline]] inline double log2_any(double x) {
  if (x >= std::numeric_limits<double>::min() && x <= std::numeric_limits<double>::max()) return log2_normal(x);
  return std::log2(x);
}

// lod_from_width(footprint_width_texels(fp, w, h)) from the squared width: log2(|a|^2) / 2 skips both
// square roots and differs from log2(|a|) by rounding alone (~1e-16). Zero, NaN and infinite widths give
// what lod_from_width gives; squared widths that overflow (widths > 1e154) or underflow (< 1e-154) give
// +-inf, which select the same levels as the huge and tiny lods they replace. Squared widths above 1
// (every lod that blends two levels) take log2_normal, as the batched trilinear does.
[[gnu::always_inline]] inline double footprint_lod(const Footprint& fp, int w, int h) {
  const glm::dvec2 a = fp.dx * glm::dvec2(w, h), b = fp.dy * glm::dvec2(w, h);
  const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y;
  if (std::isnan(a2) || std::isnan(b2)) return std::numeric_limits<double>::infinity();
  const double w2 = a2 > b2 ? a2 : b2;
  if (w2 > 1.0 && w2 <= std::numeric_limits<double>::max()) return 0.5 * log2_normal(w2);
  return 0.5 * std::log2(w2);
}

// Two neighbouring levels and the weight of the coarser one, for a continuous lod and n levels.
// lod <= 0 gives level 0 alone; lod >= n - 1 gives the coarsest alone; in between the blend is linear in
// lod, continuous at every integer including 0 -> 1.
struct LevelBlend {
  int fine = 0;
  int coarse = 0;
  double t = 0.0;  // weight of `coarse`
};

inline LevelBlend blend_levels(double lod, int levels) {
  if (!(lod > 0.0)) return {0, 0, 0.0};  // also NaN, which cannot reach here but must not index
  if (lod >= double(levels - 1)) return {levels - 1, levels - 1, 0.0};
  int fine = int(lod);  // lod > 0 here: truncation is floor
  return {fine, fine + 1, lod - double(fine)};
}

}  // namespace tt
