// The single lookups' fast reads for CPUs with AVX2 (texture/simd/kernels.h): bilinear, trilinear and the
// anisotropic probes' sum. The baseline ones (texture/basic_filters.cpp) spend most of their instructions
// on floors: baseline x86-64 has no rounding instruction, so each of the four floors a level pair needs
// (the coordinate's period, then the texel's) is a truncation, a conversion back and a compare, and the
// period's comes with a branch on |u| < 2^52. SSE4.1's roundpd takes both axes' floors in one
// instruction, the VEX forms need no register copies, and the wrap modes and non-finite coordinates
// become selects: 280 -> ~220 simulated instructions a trilinear lookup.
//
// The same operations in the same order as the baseline reads, so the same bits: the bilinear read and
// the log2 are the baseline's own source (texture/fast_read.inc, texture/log2_normal.inc, included here
// inside an anonymous namespace), the reduction and the lod below repeat texture/wrap.h's
// reduce_coordinate and texture/lod.h's footprint_lod and blend_levels. tests/texture/trilinear_test.cpp
// and bilinear_test.cpp compare each with the general path; ctest runs them under TT_SIMD=scalar as well.
// Built with -mavx2 -ffp-contract=off; nothing here is inline code of the project's headers.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "texture/log2_table.h"  // constants only
#include "texture/simd/kernels.h"

namespace {

using tt::kLog2Table;
#include "texture/log2_normal.inc"
#include "texture/fast_read.inc"

using tt::simd::FastRead;

constexpr int32_t kRepeat = 0, kClamp = 1, kMirror = 2;

__m128d lane_mask(bool u, bool v) { return _mm_castsi128_pd(_mm_set_epi64x(v ? -1 : 0, u ? -1 : 0)); }

// reduce_coordinate on both axes (u low): repeat u - floor(u), mirror u - 2 floor(u / 2), clamp into
// [-1, 2]; NaN gives 0, +inf 1 and -inf 0 whatever the wrap.
inline __m128d reduce(const FastRead& r, __m128d u) {
  __m128d out = _mm_sub_pd(u, _mm_floor_pd(u));
  if (r.wrap_u != kRepeat || r.wrap_v != kRepeat) [[unlikely]] {
    const __m128d mirror = _mm_sub_pd(u, _mm_mul_pd(_mm_set1_pd(2.0), _mm_floor_pd(_mm_mul_pd(_mm_set1_pd(0.5), u))));
    // u < -1 ? -1 : (u > 2 ? 2 : u), for finite u
    const __m128d clamp = _mm_min_pd(_mm_max_pd(u, _mm_set1_pd(-1.0)), _mm_set1_pd(2.0));
    out = _mm_blendv_pd(out, clamp, lane_mask(r.wrap_u == kClamp, r.wrap_v == kClamp));
    out = _mm_blendv_pd(out, mirror, lane_mask(r.wrap_u == kMirror, r.wrap_v == kMirror));
  }
  const __m128d magnitude = _mm_andnot_pd(_mm_set1_pd(-0.0), u);
  const __m128d finite = _mm_cmple_pd(magnitude, _mm_set1_pd(__DBL_MAX__));  // false for inf and NaN
  const __m128d infinite = _mm_and_pd(_mm_cmpeq_pd(u, _mm_set1_pd(__builtin_inf())), _mm_set1_pd(1.0));
  return _mm_blendv_pd(infinite, out, finite);
}

// blend_levels: the two levels around lod and the coarser one's weight.
struct Blend {
  int fine, coarse;
  double t;
};

inline Blend blend(double lod, int levels) {
  if (!(lod > 0.0)) return {0, 0, 0.0};
  if (lod >= double(levels - 1)) return {levels - 1, levels - 1, 0.0};
  const int fine = int(lod);
  return {fine, fine + 1, lod - double(fine)};
}

// footprint_lod, then blend: NaN widths read the coarsest level, squared widths <= 1 (lod <= 0, -inf
// included) level 0, infinite ones the coarsest; the rest 0.5 log2_normal(w^2).
inline Blend footprint_blend(const FastRead& r, const double* fp) {
  const double w = double(r.width), h = double(r.height);
  const double ax = fp[2] * w, ay = fp[3] * h, bx = fp[4] * w, by = fp[5] * h;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const int top = r.count - 1;
  if (a2 != a2 || b2 != b2) return {top, top, 0.0};
  const double w2 = a2 > b2 ? a2 : b2;
  if (!(w2 > 1.0)) return {0, 0, 0.0};
  if (!(w2 <= __DBL_MAX__)) return {top, top, 0.0};
  return blend(0.5 * log2_normal(w2), r.count);
}

// The register halves as they are returned (vmovhlps: a move of bits, NaN payloads included).
inline tt::simd::TexelBits bits(__m128 v) {
  return {_mm_cvtsd_f64(_mm_castps_pd(v)), _mm_cvtsd_f64(_mm_castps_pd(_mm_movehl_ps(v, v)))};
}

inline __m128 at_blend(const FastRead& r, const double* uv, Blend b) {
  const __m128d reduced = reduce(r, _mm_loadu_pd(uv));
  __m128 v = bilinear_fast(r.levels[b.fine], reduced);
  if (b.t != 0.0) v = lerp(v, bilinear_fast(r.levels[b.coarse], reduced), _mm_set1_ps(float(b.t)));
  return v;
}

}  // namespace

namespace tt::simd {

TexelBits bilinear_read_avx2(const FastRead& r, const double* uv) {
  return bits(bilinear_fast(r.levels[0], reduce(r, _mm_loadu_pd(uv))));
}

TexelBits trilinear_read_avx2(const FastRead& r, const double* fp) { return bits(at_blend(r, fp, footprint_blend(r, fp))); }

TexelBits trilinear_at_lod_read_avx2(const FastRead& r, const double* uv, double lod) {
  return bits(at_blend(r, uv, blend(lod, r.count)));
}

// Probe k at uv + ((k + 1/2) / n - 1/2) axis (probe_point), its trilinear value widened to double and
// summed in probe order, two channels a register: sum_along's operations.
void trilinear_sum_along_avx2(const FastRead& r, const double* uv, const double* axis, int n, double lod, double* sum) {
  const Blend b = blend(lod, r.count);
  const FastLevel &fine = r.levels[b.fine], &coarse = r.levels[b.coarse];
  const __m128 t = _mm_set1_ps(float(b.t));
  const __m128d centre = _mm_loadu_pd(uv), along = _mm_loadu_pd(axis);
  __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) / n - 0.5;
    const __m128d reduced = reduce(r, _mm_add_pd(centre, _mm_mul_pd(along, _mm_set1_pd(s))));
    __m128 v = bilinear_fast(fine, reduced);
    if (b.t != 0.0) v = lerp(v, bilinear_fast(coarse, reduced), t);
    lo = _mm_add_pd(lo, _mm_cvtps_pd(v));
    hi = _mm_add_pd(hi, _mm_cvtps_pd(_mm_movehl_ps(v, v)));
  }
  _mm_storeu_pd(sum, lo);
  _mm_storeu_pd(sum + 2, hi);
}

}  // namespace tt::simd
