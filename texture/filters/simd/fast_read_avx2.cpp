// The single lookups' fast reads for CPUs with AVX2 (texture/filters/simd/kernels.h): bilinear, trilinear and the
// anisotropic probes' sum. The baseline ones (texture/filters/basic_filters.cpp) spend most of their instructions
// on floors: baseline x86-64 has no rounding instruction, so each of the four floors a level pair needs
// (the coordinate's period, then the texel's) is a truncation, a conversion back and a compare, and the
// period's comes with a branch on |u| < 2^52. SSE4.1's roundpd takes both axes' floors in one
// instruction, the VEX forms need no register copies, and the wrap modes and non-finite coordinates
// become selects (docs/simd.md has the instruction counts).
//
// The same operations in the same order as the baseline reads, so the same bits: the bilinear read and
// the log2 are the baseline's own source (texture/filters/simd/fast_read.inc, texture/core/log2_normal.inc, included
// here inside an anonymous namespace), the reduction and the lod below repeat texture/core/wrap.h's reduce_coordinate
// and texture/core/lod.h's footprint_lod and blend_levels. The fast-path tests
// (tests/texture/filters/trilinear_test.cpp, aniso_test.cpp) compare each with the general path; ctest runs them
// under TT_SIMD=scalar as well. Built with -mavx2 -mfma -ffp-contract=off; nothing here is inline code of
// the project's headers.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "texture/core/log2_table.h"  // constants only
#include "texture/filters/simd/kernels.h"

namespace {

using tt::kLog2Table;
#include "texture/core/log2_normal.inc"
#include "texture/filters/simd/fast_read.inc"

using tt::simd::FastRead;

constexpr int32_t kRepeat = 0, kClamp = 1, kMirror = 2;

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

// reduce_coordinate on two points at once, (u, v) of the first in the low 128 bits and of the second in
// the high: repeat u - floor(u), mirror u - 2 floor(u / 2), clamp into [-1, 2]; NaN gives 0, +inf 1 and
// -inf 0 whatever the wrap.
inline __m256d lane_mask_pair(bool u, bool v) {
  return _mm256_castsi256_pd(_mm256_set_epi64x(v ? -1 : 0, u ? -1 : 0, v ? -1 : 0, u ? -1 : 0));
}

inline __m256d reduce_pair(const FastRead& r, __m256d u) {
  __m256d out = _mm256_sub_pd(u, _mm256_floor_pd(u));
  if (r.wrap_u != kRepeat || r.wrap_v != kRepeat) [[unlikely]] {
    const __m256d mirror =
        _mm256_sub_pd(u, _mm256_mul_pd(_mm256_set1_pd(2.0), _mm256_floor_pd(_mm256_mul_pd(_mm256_set1_pd(0.5), u))));
    const __m256d clamp = _mm256_min_pd(_mm256_max_pd(u, _mm256_set1_pd(-1.0)), _mm256_set1_pd(2.0));
    out = _mm256_blendv_pd(out, clamp, lane_mask_pair(r.wrap_u == kClamp, r.wrap_v == kClamp));
    out = _mm256_blendv_pd(out, mirror, lane_mask_pair(r.wrap_u == kMirror, r.wrap_v == kMirror));
  }
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), u);
  const __m256d finite = _mm256_cmp_pd(magnitude, _mm256_set1_pd(__DBL_MAX__), _CMP_LE_OQ);
  const __m256d infinite =
      _mm256_and_pd(_mm256_cmp_pd(u, _mm256_set1_pd(__builtin_inf()), _CMP_EQ_OQ), _mm256_set1_pd(1.0));
  return _mm256_blendv_pd(infinite, out, finite);
}

// The same for one point (u low).
inline __m128d reduce(const FastRead& r, __m128d u) {
  return _mm256_castpd256_pd128(reduce_pair(r, _mm256_set_m128d(u, u)));
}

// One read per level, not both in one pass of 256-bit registers (fine low, coarse high): that was tried and
// is slower, for fewer instructions (docs/simd.md): its inserts and permutes join two independent chains.
inline __m128 at_blend(const FastRead& r, const double* uv, Blend b) {
  const __m128d reduced = reduce(r, _mm_loadu_pd(uv));
  __m128 v = bilinear_fast(r.levels[b.fine], reduced);
  if (b.t != 0.0) v = lerp(v, bilinear_fast(r.levels[b.coarse], reduced), _mm_set1_ps(float(b.t)));
  return v;
}

inline __m256 lerp8(__m256 a, __m256 b, __m256 t) { return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t)); }

inline __m256 texel_pair(const float* a, const float* b) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(a)), _mm_loadu_ps(b), 1);
}

// bilinear_fast (texture/filters/simd/fast_read.inc) for two probes: the same operations, probe 0's texels in the low
// four floats of each vector, probe 1's in the high.
inline __m256 bilinear_pair(const tt::simd::FastLevel& l, __m256d reduced) {
  const __m256d size = _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(&l.width));
  const __m256d xy = _mm256_sub_pd(_mm256_mul_pd(reduced, size), _mm256_set1_pd(0.5));
  const __m256d fl = _mm256_floor_pd(xy);
  const __m128i i0 = _mm256_cvttpd_epi32(fl);               // (x0, y0, x1, y1)
  const __m128 f = _mm256_cvtpd_ps(_mm256_sub_pd(xy, fl));  // (tx0, ty0, tx1, ty1)
  const int x0 = _mm_cvtsi128_si32(i0), y0 = _mm_extract_epi32(i0, 1);
  const int x1 = _mm_extract_epi32(i0, 2), y1 = _mm_extract_epi32(i0, 3);
  const float *a0 = l.texels + 4 * size_t(l.rows[y0]), *b0 = l.texels + 4 * size_t(l.rows[y0 + 1]);
  const float *a1 = l.texels + 4 * size_t(l.rows[y1]), *b1 = l.texels + 4 * size_t(l.rows[y1 + 1]);
  const size_t c0 = 4 * size_t(l.cols[x0]), d0 = 4 * size_t(l.cols[x0 + 1]);
  const size_t c1 = 4 * size_t(l.cols[x1]), d1 = 4 * size_t(l.cols[x1 + 1]);
  const __m256 wide = _mm256_castps128_ps256(f);
  const __m256 vx = _mm256_permutevar8x32_ps(wide, _mm256_setr_epi32(0, 0, 0, 0, 2, 2, 2, 2));
  const __m256 vy = _mm256_permutevar8x32_ps(wide, _mm256_setr_epi32(1, 1, 1, 1, 3, 3, 3, 3));
  const __m256 top = lerp8(texel_pair(a0 + c0, a1 + c1), texel_pair(a0 + d0, a1 + d1), vx);
  const __m256 bottom = lerp8(texel_pair(b0 + c0, b1 + c1), texel_pair(b0 + d0, b1 + d1), vx);
  return lerp8(top, bottom, vy);
}

}  // namespace

namespace tt::simd {

TexelBits bilinear_read_avx2(const FastRead& r, const double* uv) {
  return bits(bilinear_fast(r.levels[0], reduce(r, _mm_loadu_pd(uv))));
}

TexelBits trilinear_read_avx2(const FastRead& r, const double* fp) {
  return bits(at_blend(r, fp, footprint_blend(r, fp)));
}

TexelBits trilinear_at_lod_read_avx2(const FastRead& r, const double* uv, double lod) {
  return bits(at_blend(r, uv, blend(lod, r.count)));
}

// Probe k at uv + ((k + 1/2) / n - 1/2) axis (probe_point), its trilinear value widened to double and
// summed in probe order: sum_along's operations. Two probes at a time share the 256-bit registers (their
// points, reductions, floors and lerps, lane for lane the single probe's operations); an odd last one
// goes alone.
void trilinear_sum_along_avx2(const FastRead& r, const double* uv, const double* axis, int n, double lod, double* sum) {
  const Blend b = blend(lod, r.count);
  const FastLevel &fine = r.levels[b.fine], &coarse = r.levels[b.coarse];
  const bool blends = b.t != 0.0;
  const __m256 t = _mm256_set1_ps(float(b.t));
  const __m256d centre = _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(uv));
  const __m256d along = _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(axis));
  __m256d acc = _mm256_setzero_pd();  // (r, g, b, a)
  int k = 0;
  for (; k + 1 < n; k += 2) {
    const double s0 = (k + 0.5) / n - 0.5, s1 = ((k + 1) + 0.5) / n - 0.5;
    const __m256d reduced = reduce_pair(r, _mm256_add_pd(centre, _mm256_mul_pd(along, _mm256_set_pd(s1, s1, s0, s0))));
    __m256 v = bilinear_pair(fine, reduced);
    if (blends) v = lerp8(v, bilinear_pair(coarse, reduced), t);
    acc = _mm256_add_pd(acc, _mm256_cvtps_pd(_mm256_castps256_ps128(v)));
    acc = _mm256_add_pd(acc, _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1)));
  }
  if (k < n) {
    const double s = (k + 0.5) / n - 0.5;
    const __m128d p =
        _mm_add_pd(_mm256_castpd256_pd128(centre), _mm_mul_pd(_mm256_castpd256_pd128(along), _mm_set1_pd(s)));
    const __m128d reduced = reduce(r, p);
    __m128 v = bilinear_fast(fine, reduced);
    if (blends) v = lerp(v, bilinear_fast(coarse, reduced), _mm256_castps256_ps128(t));
    acc = _mm256_add_pd(acc, _mm256_cvtps_pd(v));
  }
  _mm256_storeu_pd(sum, acc);
}

}  // namespace tt::simd
