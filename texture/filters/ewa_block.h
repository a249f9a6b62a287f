#pragma once
// EWA's small-ellipse block: the Gaussian-weighted sum over a box of at most 8 x 8 texels in one pass,
// no per-line span and no branch per texel (texture/filters/ewa_filter.h says when the filter uses it).
//
// What is summed. Position k of line o of the box has r^2 = (a d + b e) d + c e^2, d = d0 + k, e = e0 + o,
// in float; it counts when r^2 <= 1 and adds w * texel to the sum, w = exp(-alpha r^2) - exp(-alpha) as
// the filter defines it (texture/filters/ewa_filter.h). Texels outside the ellipse are loaded (the box is inside
// the level) but masked to +0, so an infinite or NaN texel there cannot reach the sum.
//
// The weight. exp(-alpha r^2) = 2^y, y = -alpha log2(e) r^2 in [-alpha log2(e), 0], split as y = n + f,
// n = round(y), f in [-1/2, 1/2]: 2^f is a degree-5 polynomial (fitted by weighted least squares to
// 2^f's relative error on 4000 Chebyshev nodes; in float, Horner's rule, at most 2.2e-7 relative over the
// interval), 2^n is added to the float's exponent bits. No table and no gather; the line scan
// (ewa_filter.h, Speed) takes the same weight through the lines kernel below.
//
// Order. Each of 8 position lanes keeps its own running sums over the lines; they are combined at the end
// as a 256-bit vector would combine them (texel sums: lanes 0+2+4+6 and 1+3+5+7 in that order, then the
// two; weights: (0+4)+(2+6) and (1+5)+(3+7), then the two). The scalar kernel here and the AVX2 one
// (texture/filters/simd/ewa_block_avx2.cpp) perform the same roundings in that order, so they agree bit for bit;
// this file is built with -ffp-contract=off for that.
#include "texture/filters/simd/kernels.h"

namespace tt {

using EwaBlockKernel = void (*)(const simd::EwaBlockView&, simd::EwaBlockSum&);
using EwaLinesKernel = void (*)(const simd::EwaLinesView&, simd::EwaBlockSum&);

// The kernels' own exp(-alpha) for exp2_scale = -alpha log2(e): the `edge` that makes w(1) exactly 0.
float ewa_block_edge(float exp2_scale);

// The weight of one position, r^2 clamped to [0, 1] (the ellipse test is the caller's).
float ewa_block_weight(const simd::EwaBlockView& v, float r2);

// The specification, in plain C++.
void ewa_block_scalar(const simd::EwaBlockView& v, simd::EwaBlockSum& out);

// The line scan's specification: the same per position, lines of any length and start (kernels.h).
void ewa_lines_scalar(const simd::EwaLinesView& v, simd::EwaBlockSum& out);

// The kernels for a SIMD path (texture/core/simd_path.h): AVX2 for avx2 and avx512 where built, else scalar.
enum class SimdPath;
EwaBlockKernel ewa_block_kernel(SimdPath path);
EwaLinesKernel ewa_lines_kernel(SimdPath path);

}  // namespace tt
