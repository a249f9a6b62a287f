#include "texture/filters/ewa_block.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "texture/core/simd_path.h"

namespace tt {

using simd::kExp2Poly;
using simd::kExp2Shift;

namespace {

// 2^y for y in [-125, 0]: y = n + f with n an integer (rounded to nearest through the 1.5 * 2^23 shift)
// and f in [-1/2, 1/2]; 2^f from its degree-5 polynomial, 2^n added to the exponent bits.
float exp2_block(float y) {
  y = y > -125.0f ? y : -125.0f;
  const float n = (y + kExp2Shift) - kExp2Shift;
  const float f = y - n;
  float p = kExp2Poly[5];
  for (int k = 4; k >= 0; --k) p = p * f + kExp2Poly[k];
  uint32_t bits;
  std::memcpy(&bits, &p, sizeof bits);
  bits += uint32_t(int32_t(n)) << 23;
  std::memcpy(&p, &bits, sizeof p);
  return p;
}

float ewa_block_weight_impl(float exp2_scale, float edge, float r2) {
  float x = r2 > 0.0f ? r2 : 0.0f;  // NaN -> 0
  x = x < 1.0f ? x : 1.0f;
  const float w = exp2_block(x * exp2_scale) - edge;
  return w > 0.0f ? w : 0.0f;
}

// The 8 lanes' sums combined as a 256-bit vector combines them (ewa_block.h, Order).
void combine_lanes(const float (&acc)[simd::kEwaBlockMax][4], const float (&wacc)[simd::kEwaBlockMax], int count,
                   simd::EwaBlockSum& out) {
  for (int ch = 0; ch < 4; ++ch) {
    const float even = ((acc[0][ch] + acc[2][ch]) + acc[4][ch]) + acc[6][ch];
    const float odd = ((acc[1][ch] + acc[3][ch]) + acc[5][ch]) + acc[7][ch];
    out.sum[ch] = even + odd;
  }
  out.wsum = ((wacc[0] + wacc[4]) + (wacc[2] + wacc[6])) + ((wacc[1] + wacc[5]) + (wacc[3] + wacc[7]));
  out.count = count;
}

}  // namespace

float ewa_block_edge(float exp2_scale) { return exp2_block(exp2_scale); }

float ewa_block_weight(const simd::EwaBlockView& v, float r2) {
  return ewa_block_weight_impl(v.exp2_scale, v.edge, r2);
}

void ewa_block_scalar(const simd::EwaBlockView& v, simd::EwaBlockSum& out) {
  // A box is n_outer lines of n_inner positions from the same start: the lines kernel's sums, the same
  // bits (a line of at most 8 positions is one chunk, its inside bits one byte).
  simd::EwaLine lines[simd::kEwaBlockMax];
  for (int o = 0; o < v.n_outer; ++o)
    lines[o] =
        v.inner_offsets
            ? simd::EwaLine{v.texels + 4 * ptrdiff_t(v.outer_offsets[o]),
                            4,
                            v.n_inner,
                            v.d0,
                            v.e0 + float(o),
                            v.inner_offsets}
            : simd::EwaLine{v.texels + o * v.outer_stride, v.inner_stride, v.n_inner, v.d0, v.e0 + float(o), nullptr};
  simd::EwaLinesView lv{lines, v.n_outer, v.a, v.b, v.c, v.exp2_scale, v.edge, out.inside};
  ewa_lines_scalar(lv, out);
}

void ewa_lines_scalar(const simd::EwaLinesView& v, simd::EwaBlockSum& out) {
  constexpr int kLanes = simd::kEwaBlockMax;
  float acc[kLanes][4] = {}, wacc[kLanes] = {};
  int count = 0;
  uint8_t* inside = v.inside;
  for (int l = 0; l < v.n_lines; ++l) {
    const simd::EwaLine& line = v.lines[l];
    const float be = v.b * line.e, ce = (v.c * line.e) * line.e;
    for (int j = 0; j < line.count; j += kLanes) {
      // One chunk of 8 positions, as the vector kernel takes them: the pairs it loads are those with a
      // position in the line.
      const int used = 2 * ((std::min(line.count - j, kLanes) + 1) / 2);
      unsigned bits = 0;
      for (int k = 0; k < kLanes; ++k) {
        const float d = line.d0 + float(j + k);
        const float r2 = (v.a * d + be) * d + ce;
        const bool in = r2 <= 1.0f && j + k < line.count;
        const float w = in ? ewa_block_weight_impl(v.exp2_scale, v.edge, r2) : 0.0f;
        wacc[k] += w;
        bits |= unsigned(in) << k;
        if (k >= used) continue;
        for (int ch = 0; ch < 4; ++ch) {
          const float texel = j + k < line.count ? simd::ewa_texel(line, j + k)[ch] : 0.0f;
          acc[k][ch] += in ? w * texel : 0.0f;
        }
      }
      if (inside) *inside++ = uint8_t(bits);
      count += __builtin_popcount(bits);
    }
  }
  combine_lanes(acc, wacc, count, out);
}

#if defined(TT_X86_KERNELS)
namespace {

// Whether a path gets the AVX2 kernels: avx2 and avx512, where built and on this CPU.
bool use_avx2(SimdPath path) { return path != SimdPath::Scalar && simd_path_supported(path); }

}  // namespace

EwaLinesKernel ewa_lines_kernel(SimdPath path) { return use_avx2(path) ? simd::ewa_lines_avx2 : ewa_lines_scalar; }
EwaBlockKernel ewa_block_kernel(SimdPath path) { return use_avx2(path) ? simd::ewa_block_avx2 : ewa_block_scalar; }
#else
EwaLinesKernel ewa_lines_kernel(SimdPath) { return ewa_lines_scalar; }
EwaBlockKernel ewa_block_kernel(SimdPath) { return ewa_block_scalar; }
#endif

}  // namespace tt
