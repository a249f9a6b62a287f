// EWA's small-ellipse block (texture/filters/simd/kernels.h, texture/filters/ewa_block.h) with 8 positions of a line in
// one 256-bit vector: r^2, the inside test and the weight of all 8 at once, then the texels two at a time
// (one per 128-bit half). Built with -mavx2 -mfma -ffp-contract=off (texture/CMakeLists.txt); reached
// only through ewa_block_kernel(), after the CPU check.
//
// The scalar kernel (texture/filters/ewa_block.cpp) is the specification: every operation below is one of its
// roundings in its order (no fused multiply-add), so the two agree bit for bit.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "texture/filters/simd/kernels.h"

namespace {

using tt::simd::kExp2Poly;

// Two texels (a pair of positions) of a line; the second is zero when the line ends after the first,
// so no read leaves the box.
__m256 load_pair(const float* first, ptrdiff_t inner_stride, bool second) {
  const __m128 lo = _mm_loadu_ps(first);
  if (!second) return _mm256_zextps128_ps256(lo);
  if (inner_stride == 4) return _mm256_loadu_ps(first);
  return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), _mm_loadu_ps(first + inner_stride), 1);
}

// The summed pairs s (texel lanes 2p in the low half, 2p + 1 in the high one) and the weight lanes, combined
// as ewa_block.cpp's combine_lanes combines them.
void finish(__m256 s, __m256 wacc, int count, tt::simd::EwaBlockSum& out) {
  _mm_storeu_ps(out.sum, _mm_add_ps(_mm256_castps256_ps128(s), _mm256_extractf128_ps(s, 1)));
  const __m128 h4 = _mm_add_ps(_mm256_castps256_ps128(wacc), _mm256_extractf128_ps(wacc, 1));
  const __m128 h2 = _mm_add_ps(h4, _mm_movehl_ps(h4, h4));
  out.wsum = _mm_cvtss_f32(_mm_add_ss(h2, _mm_shuffle_ps(h2, h2, 1)));
  out.count = count;
}

// ewa_block.cpp's exp2_block, 8 at a time.
__m256 exp2_block(__m256 y) {
  const __m256 shift = _mm256_set1_ps(tt::simd::kExp2Shift);
  y = _mm256_max_ps(y, _mm256_set1_ps(-125.0f));
  const __m256 n = _mm256_sub_ps(_mm256_add_ps(y, shift), shift);
  const __m256 f = _mm256_sub_ps(y, n);
  __m256 p = _mm256_set1_ps(kExp2Poly[5]);
  for (int k = 4; k >= 0; --k) p = _mm256_add_ps(_mm256_mul_ps(p, f), _mm256_set1_ps(kExp2Poly[k]));
  const __m256i bits = _mm256_add_epi32(_mm256_castps_si256(p), _mm256_slli_epi32(_mm256_cvttps_epi32(n), 23));
  return _mm256_castsi256_ps(bits);
}

}  // namespace

namespace {

using tt::simd::EwaBlockSum;
using tt::simd::EwaBlockView;

// How a box's texels are addressed: adjacent along the lines (inner_stride 4), strided, or through the
// view's offsets.
enum Access { kContiguous, kStrided, kOffsets };

// Two texels of a line through offsets (a box's inner ones, or a line's): positions k and k + 1 at line + 4
// inner[k] and line + 4 inner[k + 1], the second zero past the line's end.
__m256 load_pair_offsets(const float* line, const uint32_t* inner, int k, bool second) {
  const __m128 lo = _mm_loadu_ps(line + 4 * ptrdiff_t(inner[k]));
  if (!second) return _mm256_zextps128_ps256(lo);
  return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), _mm_loadu_ps(line + 4 * ptrdiff_t(inner[k + 1])), 1);
}

// The kernel for lines of 2 * kPairs - 1 or 2 * kPairs texels, the pairs unrolled.
template <int kPairs, Access kAccess>
void block(const EwaBlockView& v, EwaBlockSum& out) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 d = _mm256_add_ps(_mm256_set1_ps(v.d0), lane);
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 scale = _mm256_set1_ps(v.exp2_scale), edge = _mm256_set1_ps(v.edge);
  const __m256 in_line = _mm256_cmp_ps(lane, _mm256_set1_ps(float(v.n_inner)), _CMP_LT_OQ);
  const __m256 ad = _mm256_mul_ps(_mm256_set1_ps(v.a), d);
  const bool last_pair_full = v.n_inner == 2 * kPairs;
  const ptrdiff_t step = kAccess == kContiguous ? 4 : v.inner_stride;
  __m256 acc[kPairs];
  for (int p = 0; p < kPairs; ++p) acc[p] = zero;
  __m256 wacc = zero;
  int count = 0;
  for (int o = 0; o < v.n_outer; ++o) {
    const float e = v.e0 + float(o), be = v.b * e, ce = (v.c * e) * e;
    const __m256 r2 = _mm256_add_ps(_mm256_mul_ps(_mm256_add_ps(ad, _mm256_set1_ps(be)), d), _mm256_set1_ps(ce));
    const __m256 in = _mm256_and_ps(_mm256_cmp_ps(r2, one, _CMP_LE_OQ), in_line);
    const int bits = _mm256_movemask_ps(in);
    out.inside[o] = uint8_t(bits);
    const __m256 x = _mm256_min_ps(_mm256_max_ps(r2, zero), one);  // NaN -> 0, like the scalar kernel
    const __m256 w = _mm256_and_ps(_mm256_max_ps(_mm256_sub_ps(exp2_block(_mm256_mul_ps(x, scale)), edge), zero), in);
    wacc = _mm256_add_ps(wacc, w);
    count += __builtin_popcount(unsigned(bits));
    const float* line =
        kAccess == kOffsets ? v.texels + 4 * ptrdiff_t(v.outer_offsets[o]) : v.texels + o * v.outer_stride;
    for (int p = 0; p < kPairs; ++p) {
      const __m256i spread = _mm256_setr_epi32(2 * p, 2 * p, 2 * p, 2 * p, 2 * p + 1, 2 * p + 1, 2 * p + 1, 2 * p + 1);
      const bool second = p + 1 < kPairs || last_pair_full;
      const __m256 tex = kAccess == kOffsets ? load_pair_offsets(line, v.inner_offsets, 2 * p, second)
                                             : load_pair(line + 2 * p * step, step, second);
      const __m256 prod =
          _mm256_and_ps(_mm256_mul_ps(_mm256_permutevar8x32_ps(w, spread), tex), _mm256_permutevar8x32_ps(in, spread));
      acc[p] = _mm256_add_ps(acc[p], prod);
    }
  }
  // ((acc0 + acc1) + acc2) + acc3 with the pairs never loaded +0: adding them changes nothing, because no
  // sum here is -0 (each starts at +0 and IEEE addition of opposite values gives +0).
  __m256 s = acc[0];
  for (int p = 1; p < kPairs; ++p) s = _mm256_add_ps(s, acc[p]);
  finish(s, wacc, count, out);
}

template <Access kAccess>
void block_any(const EwaBlockView& v, EwaBlockSum& out) {
  switch ((v.n_inner + 1) / 2) {
    case 1: return block<1, kAccess>(v, out);
    case 2: return block<2, kAccess>(v, out);
    case 3: return block<3, kAccess>(v, out);
    default: return block<4, kAccess>(v, out);
  }
}

// One chunk's weights (positions j .. j + 7 of a line) into the pair accumulators; returns the inside bits.
// `remaining` (1 .. 8) positions of the chunk are in the line.
template <bool kOffsets>
inline int lines_chunk(const tt::simd::EwaLinesView& v, const tt::simd::EwaLine& line, int j, __m256 be, __m256 ce,
                       __m256 acc[4], __m256& wacc) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 k = _mm256_add_ps(lane, _mm256_set1_ps(float(j)));  // exact: small integers
  const __m256 d = _mm256_add_ps(_mm256_set1_ps(line.d0), k);
  const __m256 r2 = _mm256_add_ps(_mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(v.a), d), be), d), ce);
  const __m256 in = _mm256_and_ps(_mm256_cmp_ps(r2, one, _CMP_LE_OQ),
                                  _mm256_cmp_ps(k, _mm256_set1_ps(float(line.count)), _CMP_LT_OQ));
  const __m256 x = _mm256_min_ps(_mm256_max_ps(r2, zero), one);
  const __m256 w = _mm256_and_ps(
      _mm256_max_ps(_mm256_sub_ps(exp2_block(_mm256_mul_ps(x, _mm256_set1_ps(v.exp2_scale))), _mm256_set1_ps(v.edge)),
                    zero),
      in);
  wacc = _mm256_add_ps(wacc, w);
  const int remaining = line.count - j < 8 ? line.count - j : 8;
  const int pairs = (remaining + 1) / 2;
  const ptrdiff_t step = line.stride;
  const float* first = line.texels + ptrdiff_t(j) * step;
  for (int p = 0; p < pairs; ++p) {
    const __m256i spread = _mm256_setr_epi32(2 * p, 2 * p, 2 * p, 2 * p, 2 * p + 1, 2 * p + 1, 2 * p + 1, 2 * p + 1);
    const __m256 tex = kOffsets ? load_pair_offsets(line.texels, line.offsets, j + 2 * p, 2 * p + 1 < remaining)
                                : load_pair(first + 2 * p * step, step, 2 * p + 1 < remaining);
    const __m256 prod =
        _mm256_and_ps(_mm256_mul_ps(_mm256_permutevar8x32_ps(w, spread), tex), _mm256_permutevar8x32_ps(in, spread));
    acc[p] = _mm256_add_ps(acc[p], prod);
  }
  return _mm256_movemask_ps(in);
}

}  // namespace

namespace tt::simd {

void ewa_lines_avx2(const EwaLinesView& v, EwaBlockSum& out) {
  const __m256 zero = _mm256_setzero_ps();
  __m256 acc[4] = {zero, zero, zero, zero};
  __m256 wacc = zero;
  int count = 0;
  uint8_t* inside = v.inside;
  for (int l = 0; l < v.n_lines; ++l) {
    const EwaLine& line = v.lines[l];
    const float be = v.b * line.e, ce = (v.c * line.e) * line.e;
    const __m256 bev = _mm256_set1_ps(be), cev = _mm256_set1_ps(ce);
    for (int j = 0; j < line.count; j += 8) {
      const int bits = line.offsets ? lines_chunk<true>(v, line, j, bev, cev, acc, wacc)
                                    : lines_chunk<false>(v, line, j, bev, cev, acc, wacc);
      if (inside) *inside++ = uint8_t(bits);
      count += __builtin_popcount(unsigned(bits));
    }
  }
  const __m256 s = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(acc[0], acc[1]), acc[2]), acc[3]);
  finish(s, wacc, count, out);
}

void ewa_block_avx2(const EwaBlockView& v, EwaBlockSum& out) {
  if (v.inner_offsets) return block_any<kOffsets>(v, out);
  if (v.inner_stride == 4) return block_any<kContiguous>(v, out);
  block_any<kStrided>(v, out);
}

}  // namespace tt::simd
