// The trilinear kernel, written once for both instruction sets. Included by trilinear_avx2.cpp and
// trilinear_avx512.cpp inside an anonymous namespace, after each has defined `struct V`: its vector of
// doubles D (V::kLanes of them), the int32 vector I and float vector F of the same lane count, the
// 64-bit integer vector Q, the comparison mask M, and the operations used below. Everything here has
// internal linkage, so no copy compiled with AVX can stand in for code that runs before the CPU check.
//
// A block of kBlock = 2 * V::kLanes items runs in two phases:
//   1. set-up, V::kLanes items a vector: the level pair and blend weight (blend_levels of lod.h), the
//      coordinate reduced into one period (reduce_coordinate, repeat), and per level the four texel
//      indices and the two bilinear weights (sample_bilinear_reduced), with the same double operations
//      in the same order as the scalar code, so every index and weight has the scalar path's bits;
//   2. filtering, one item at a time on its four channels: eight 16-byte texel loads and the same float
//      lerps as the scalar path (no fused multiply-add: the kernels are built with -ffp-contract=off).
// The log2 of the lod (below) is lod.h's log2_normal, lane by lane, so every result is the scalar path's.

constexpr int kBlock = 2 * V::kLanes;
static_assert(kBlock <= 16, "Block arrays hold 16 items");

struct Block {
  alignas(64) int32_t level[2][16];
  alignas(64) int32_t idx[2][4][16];  // level, texel (a b / c d), item
  alignas(64) float tx[2][16];
  alignas(64) float ty[2][16];
  alignas(64) float t[16];
  alignas(64) double t_exact[16];  // the scalar path tests this double against 0, not its float
  alignas(64) float blends[16];    // 0 where t_exact == 0 (the fine level alone), else 1
};

// reduce_coordinate for repeat: NaN -> 0, +inf -> 1, -inf -> 0, else u - floor(u).
D reduce_repeat(D u) {
  const D r = V::sub(u, V::floor(u));
  const D finite = V::select(V::cmp<_CMP_ORD_Q>(r, r), r, V::set1(0.0));  // inf - inf and NaN: NaN
  return V::select(V::cmp<_CMP_EQ_OQ>(u, V::set1(__builtin_inf())), V::set1(1.0), finite);
}

// texture/core/texel_layout.h's tiled parts, lane by lane: 8 x 8 tiles in rows of `tiles_x`, Morton order
// inside (x on the even bits of the low six, y on the odd), index = row + col. A level's indices fit
// int32: batch_lookup.cpp admits fewer than 2^31 stored texels.
I tiled_col(I x) { return V::or_i(V::slli_i<3>(V::and_i(x, V::set1_i(~7))), V::spread3_i(x)); }
I tiled_row(I y, I tiles_x) {
  return V::or_i(V::slli_i<6>(V::mullo_i(V::srli_i<3>(y), tiles_x)), V::slli_i<1>(V::spread3_i(y)));
}

// One level's bilinear set-up: texel indices (repeat wrap) and weights, into slot `which` of the block.
[[gnu::always_inline]] inline void bilinear_setup(const tt::simd::PyramidView& p, D ru, D rv, I level, Block& b,
                                                  int which, int o) {
  // Level k is max(1, W >> k) x max(1, H >> k) (pyramid.h; batch_lookup.cpp checks it before calling).
  const I one = V::set1_i(1);
  const I w = V::max_i(V::srlv_i(V::set1_i(p.width), level), one);
  const I h = V::max_i(V::srlv_i(V::set1_i(p.height), level), one);
  const D x = V::sub(V::mul(ru, V::cvt_i_d(w)), V::set1(0.5));
  const D y = V::sub(V::mul(rv, V::cvt_i_d(h)), V::set1(0.5));
  const D fx = V::floor(x), fy = V::floor(y);
  V::store_f(&b.tx[which][o], V::cvt_d_f(V::sub(x, fx)));
  V::store_f(&b.ty[which][o], V::cvt_d_f(V::sub(y, fy)));
  // ru, rv in [0, 1]: x0 in [-1, W - 1] and x0 + 1 in [0, W]; wrap -1 -> W - 1 and W -> 0.
  const I x0 = V::cvt_d_i(fx), y0 = V::cvt_d_i(fy);
  const I x1 = V::add_i(x0, one), y1 = V::add_i(y0, one);
  const I xa = V::add_i(x0, V::and_i(w, V::srai31_i(x0)));
  const I ya = V::add_i(y0, V::and_i(h, V::srai31_i(y0)));
  const I xb = V::sub_i(x1, V::and_i(w, V::cmpeq_i(x1, w)));
  const I yb = V::sub_i(y1, V::and_i(h, V::cmpeq_i(y1, h)));
  I ra, rb, ca = xa, cb = xb;
  if (p.tiled) {
    const I tiles_x = V::srli_i<3>(V::add_i(w, V::set1_i(7)));
    ra = tiled_row(ya, tiles_x), rb = tiled_row(yb, tiles_x), ca = tiled_col(xa), cb = tiled_col(xb);
  } else {
    ra = V::mullo_i(ya, w), rb = V::mullo_i(yb, w);
  }
  V::store_i(&b.idx[which][0][o], V::add_i(ra, ca));
  V::store_i(&b.idx[which][1][o], V::add_i(ra, cb));
  V::store_i(&b.idx[which][2][o], V::add_i(rb, ca));
  V::store_i(&b.idx[which][3][o], V::add_i(rb, cb));
}

// blend_levels and the per-level set-up for V::kLanes items at lane offset o of the block.
[[gnu::always_inline]] inline void setup_lanes(const tt::simd::PyramidView& p, D u, D v, D lod, Block& b, int o) {
  const D top = V::set1(double(p.count - 1));
  const D fl = V::floor(lod);
  const M low = V::cmp<_CMP_NGT_UQ>(lod, V::set1(0.0));  // !(lod > 0): NaN too
  const M high = V::cmp<_CMP_GE_OQ>(lod, top);
  const D fine = V::select(low, V::set1(0.0), V::select(high, top, fl));
  const D coarse = V::select(low, V::set1(0.0), V::select(high, top, V::add(fl, V::set1(1.0))));
  const D t = V::select(V::or_m(low, high), V::set1(0.0), V::sub(lod, fl));
  const I fine_i = V::cvt_d_i(fine), coarse_i = V::cvt_d_i(coarse);
  V::store_i(&b.level[0][o], fine_i);
  V::store_i(&b.level[1][o], coarse_i);
  V::store_f(&b.t[o], V::cvt_d_f(t));
  V::store_d(&b.t_exact[o], t);
  V::store_f(&b.blends[o], V::cvt_d_f(V::select(V::cmp<_CMP_EQ_OQ>(t, V::set1(0.0)), V::set1(0.0), V::set1(1.0))));
  const D ru = reduce_repeat(u), rv = reduce_repeat(v);
  bilinear_setup(p, ru, rv, fine_i, b, 0, o);
  if (p.count > 1) bilinear_setup(p, ru, rv, coarse_i, b, 1, o);
}

__m128 lerp4(__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t)); }

__m128 bilinear4(const float* texels, const Block& b, int which, int k) {
  const __m128 a = _mm_loadu_ps(texels + 4 * size_t(uint32_t(b.idx[which][0][k])));
  const __m128 c1 = _mm_loadu_ps(texels + 4 * size_t(uint32_t(b.idx[which][1][k])));
  const __m128 c2 = _mm_loadu_ps(texels + 4 * size_t(uint32_t(b.idx[which][2][k])));
  const __m128 d = _mm_loadu_ps(texels + 4 * size_t(uint32_t(b.idx[which][3][k])));
  const __m128 tx = _mm_set1_ps(b.tx[which][k]);
  const __m128 top = lerp4(a, c1, tx), bottom = lerp4(c2, d, tx);
  return lerp4(top, bottom, _mm_set1_ps(b.ty[which][k]));
}

#if defined(__AVX512F__)  // (the AVX2 translation unit takes the #else branches)
// Phase 2, four items a 512-bit vector (each item's 4 channels in one 128-bit quarter): the same float
// operations as bilinear4 and finish's blend, lane by lane.
__m512 lerp16(__m512 a, __m512 b, __m512 t) { return _mm512_add_ps(a, _mm512_mul_ps(_mm512_sub_ps(b, a), t)); }

// Per-item floats w[k .. k+3], each repeated over its item's 4 channels.
__m512 spread4(const float* w) {
  const __m512i pattern = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  return _mm512_permutexvar_ps(pattern, _mm512_castps128_ps512(_mm_loadu_ps(w)));
}

__m512 taps4(const float* const* base, const int32_t* idx) {
  __m512 r = _mm512_castps128_ps512(_mm_loadu_ps(base[0] + 4 * size_t(uint32_t(idx[0]))));
  r = _mm512_insertf32x4(r, _mm_loadu_ps(base[1] + 4 * size_t(uint32_t(idx[1]))), 1);
  r = _mm512_insertf32x4(r, _mm_loadu_ps(base[2] + 4 * size_t(uint32_t(idx[2]))), 2);
  return _mm512_insertf32x4(r, _mm_loadu_ps(base[3] + 4 * size_t(uint32_t(idx[3]))), 3);
}

__m512 bilinear16(const tt::simd::PyramidView& p, const Block& b, int which, int k) {
  const float* base[4];
  for (int j = 0; j < 4; ++j) base[j] = p.levels[b.level[which][k + j]].texels;
  const __m512 a = taps4(base, &b.idx[which][0][k]), c1 = taps4(base, &b.idx[which][1][k]);
  const __m512 c2 = taps4(base, &b.idx[which][2][k]), d = taps4(base, &b.idx[which][3][k]);
  const __m512 tx = spread4(&b.tx[which][k]);
  return lerp16(lerp16(a, c1, tx), lerp16(c2, d, tx), spread4(&b.ty[which][k]));
}
#else
// Phase 2, two items a 256-bit vector (each item's 4 channels in one 128-bit half), as above.
__m256 lerp8(__m256 a, __m256 b, __m256 t) { return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t)); }

__m256 spread2(const float* w) {
  const __m128 pair = _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(w)));
  return _mm256_permutevar8x32_ps(_mm256_castps128_ps256(pair), _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1));
}

__m256 taps2(const float* const* base, const int32_t* idx) {
  const __m256 r = _mm256_castps128_ps256(_mm_loadu_ps(base[0] + 4 * size_t(uint32_t(idx[0]))));
  return _mm256_insertf128_ps(r, _mm_loadu_ps(base[1] + 4 * size_t(uint32_t(idx[1]))), 1);
}

__m256 bilinear8(const tt::simd::PyramidView& p, const Block& b, int which, int k) {
  const float* base[2] = {p.levels[b.level[which][k]].texels, p.levels[b.level[which][k + 1]].texels};
  const __m256 a = taps2(base, &b.idx[which][0][k]), c1 = taps2(base, &b.idx[which][1][k]);
  const __m256 c2 = taps2(base, &b.idx[which][2][k]), d = taps2(base, &b.idx[which][3][k]);
  const __m256 tx = spread2(&b.tx[which][k]);
  return lerp8(lerp8(a, c1, tx), lerp8(c2, d, tx), spread2(&b.ty[which][k]));
}
#endif

// Phase 2 for the first `count` items of the block.
void finish(const tt::simd::PyramidView& p, const Block& b, int count, float* out) {
  int k = 0;
#if defined(__AVX512F__)
  for (; k + 4 <= count; k += 4) {
    const __m512 fine = bilinear16(p, b, 0, k);
    if (p.count == 1) {
      _mm512_storeu_ps(out + 4 * k, fine);
      continue;
    }
    const __m512 blended = lerp16(fine, bilinear16(p, b, 1, k), spread4(&b.t[k]));
    const __mmask16 alone = _mm512_cmp_ps_mask(spread4(&b.blends[k]), _mm512_setzero_ps(), _CMP_EQ_OQ);
    _mm512_storeu_ps(out + 4 * k, _mm512_mask_blend_ps(alone, blended, fine));
  }
#else
  for (; k + 2 <= count; k += 2) {
    const __m256 fine = bilinear8(p, b, 0, k);
    if (p.count == 1) {
      _mm256_storeu_ps(out + 4 * k, fine);
      continue;
    }
    const __m256 blended = lerp8(fine, bilinear8(p, b, 1, k), spread2(&b.t[k]));
    const __m256 alone = _mm256_cmp_ps(spread2(&b.blends[k]), _mm256_setzero_ps(), _CMP_EQ_OQ);
    _mm256_storeu_ps(out + 4 * k, _mm256_blendv_ps(blended, fine, alone));
  }
#endif
  if (p.count == 1) {
    for (; k < count; ++k) _mm_storeu_ps(out + 4 * k, bilinear4(p.levels[0].texels, b, 0, k));
    return;
  }
  for (; k < count; ++k) {
    const __m128 fine = bilinear4(p.levels[b.level[0][k]].texels, b, 0, k);
    const __m128 coarse = bilinear4(p.levels[b.level[1][k]].texels, b, 1, k);
    const __m128 blended = lerp4(fine, coarse, _mm_set1_ps(b.t[k]));
    _mm_storeu_ps(out + 4 * k, b.t_exact[k] == 0.0 ? fine : blended);
  }
}

// log2 of a positive normal double without a division: x = 2^e m, m in [1, 2); c_i the point of
// texture/core/log2_table.h nearest m (i from m's first fraction bits), r = m (1 / c_i) - 1, |r| <= 2^-8; then
// log2 x = (log2 c_i + e) + r p(r), p the series of log2(1 + r) / r through r^6 by Estrin's scheme. Two
// table gathers take the place of a division (an atanh series would need one, and a degree-10
// polynomial). Separate multiplies and adds, no fused ones: lod.h's log2_normal repeats these operations in
// this order, so the scalar trilinear lookup picks the same lod to the bit.
D log2_normal(D x) {
  const Q bits = V::castpd_q(x);
  const D biased = V::castq_pd(V::or_q(V::srli_q<52>(bits), V::set1_q(0x4330000000000000LL)));  // 2^52 + exponent
  const D e = V::sub(biased, V::set1(4503599627370496.0 + 1023.0));
  const D m = V::castq_pd(V::or_q(V::and_q(bits, V::set1_q(0x000FFFFFFFFFFFFFLL)), V::set1_q(0x3FF0000000000000LL)));
  const Q i = V::srli_q<1>(V::add_q(V::and_q(V::srli_q<44>(bits), V::set1_q(0xFF)), V::set1_q(1)));  // 0 .. 128
  const D r = V::sub(V::mul(m, V::gather(tt::kLog2Table.inv_c, i)), V::set1(1.0));
  const double* a = tt::kLog2Table.a;
  auto mul_add = [](D x, D y, D z) { return V::add(V::mul(x, y), z); };
  auto coef = [&](int k) { return V::set1(a[k]); };
  const D r2 = V::mul(r, r), r4 = V::mul(r2, r2);
  const D p = V::add(V::add(mul_add(coef(2), r, coef(1)), V::mul(r2, mul_add(coef(4), r, coef(3)))),
                     V::mul(r4, V::add(mul_add(coef(6), r, coef(5)), V::mul(r2, coef(7)))));
  return V::add(V::add(V::gather(tt::kLog2Table.log2_c, i), e), V::mul(r, p));
}

// lod.h's lod for the footprint's axes (dx.u, dx.v, dy.u, dy.v): 0 for widths <= 1 texel (level 0
// alone), the coarsest level for widths beyond it or NaN / infinite, else log2(width) from the squared
// width (log2(w^2) / 2, which skips the square root and differs from log2(sqrt(w^2)) by rounding only).
// top_w2: (2^(count - 1))^2, the coarsest level's width squared.
D lod_from_axes(const tt::simd::PyramidView& p, double top_w2, D dxu, D dxv, D dyu, D dyv) {
  const D w = V::set1(double(p.width)), h = V::set1(double(p.height));
  const D a0 = V::mul(dxu, w), a1 = V::mul(dxv, h), b0 = V::mul(dyu, w), b1 = V::mul(dyv, h);
  const D a2 = V::add(V::mul(a0, a0), V::mul(a1, a1)), b2 = V::add(V::mul(b0, b0), V::mul(b1, b1));
  const D w2 = V::max(a2, b2);
  const D top = V::set1(double(p.count - 1));
  const M low = V::cmp<_CMP_LE_OQ>(w2, V::set1(1.0));
  const M high = V::or_m(V::cmp<_CMP_UNORD_Q>(a2, b2), V::cmp<_CMP_GE_OQ>(w2, V::set1(top_w2)));
  const D lod = V::mul(V::set1(0.5), log2_normal(V::select(V::or_m(low, high), V::set1(2.0), w2)));
  return V::select(low, V::set1(0.0), V::select(high, top, lod));
}

// (2^(count - 1))^2, the coarsest level's width squared.
double top_width2(const tt::simd::PyramidView& p) {
  double top_w2 = 1.0;
  for (int k = 1; k < p.count; ++k) top_w2 *= 4.0;
  return top_w2;
}

// One block of m <= kBlock footprints, field f of item k at f[field][k] (kBlock readable items a field).
void footprint_block(const tt::simd::PyramidView& p, double top_w2, const double* const* f, int m, Block& b,
                     float* out) {
  for (int o = 0; o < kBlock; o += V::kLanes) {
    // One level (the bilinear filter's view): every lod reads level 0 alone, so none is computed.
    const D lod = p.count == 1 ? V::set1(0.0)
                               : lod_from_axes(p, top_w2, V::load(f[2] + o), V::load(f[3] + o), V::load(f[4] + o),
                                               V::load(f[5] + o));
    setup_lanes(p, V::load(f[0] + o), V::load(f[1] + o), lod, b, o);
  }
  finish(p, b, m, out);
}

void footprints(const tt::simd::PyramidView& p, const double* fps, size_t n, float* out) {
  Block b;
  alignas(64) double soa[6][kBlock];  // the block's footprints field by field (zeros past the end)
  const double* fields[6] = {soa[0], soa[1], soa[2], soa[3], soa[4], soa[5]};
  const double top_w2 = top_width2(p);
  for (size_t i = 0; i < n; i += kBlock) {
    const int m = int(n - i < size_t(kBlock) ? n - i : size_t(kBlock));
    const double* src = fps + 6 * i;
    if (m == kBlock) {
      for (int k = 0; k < kBlock; ++k)
        for (int f = 0; f < 6; ++f) soa[f][k] = src[6 * k + f];
    } else {
      for (int k = 0; k < kBlock; ++k)
        for (int f = 0; f < 6; ++f) soa[f][k] = k < m ? src[6 * k + f] : 0.0;
    }
    footprint_block(p, top_w2, fields, m, b, out + 4 * i);
  }
}

// footprints() reading the fields in place: whole blocks straight from the caller's arrays, the last
// partial one through a zero-padded copy (the vectors read kBlock items).
void fields(const tt::simd::PyramidView& p, const tt::simd::FootprintFields& fps, size_t n, float* out) {
  Block b;
  const double top_w2 = top_width2(p);
  size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    const double* f[6];
    for (int k = 0; k < 6; ++k) f[k] = fps.field[k] + i;
    footprint_block(p, top_w2, f, kBlock, b, out + 4 * i);
  }
  if (i == n) return;
  const int m = int(n - i);
  alignas(64) double pad[6][kBlock];
  const double* f[6];
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < kBlock; ++j) pad[k][j] = j < m ? fps.field[k][i + j] : 0.0;
    f[k] = pad[k];
  }
  footprint_block(p, top_w2, f, m, b, out + 4 * i);
}

void at_lod(const tt::simd::PyramidView& p, const double* u, const double* v, const double* lod, size_t n, float* out) {
  Block b;
  alignas(64) double pad[3][kBlock];
  for (size_t i = 0; i < n; i += kBlock) {
    const int m = int(n - i < size_t(kBlock) ? n - i : size_t(kBlock));
    const double *su = u + i, *sv = v + i, *sl = lod + i;
    if (m < kBlock) {
      for (int k = 0; k < kBlock; ++k) {
        pad[0][k] = k < m ? su[k] : 0.0;
        pad[1][k] = k < m ? sv[k] : 0.0;
        pad[2][k] = k < m ? sl[k] : 0.0;
      }
      su = pad[0], sv = pad[1], sl = pad[2];
    }
    for (int o = 0; o < kBlock; o += V::kLanes) setup_lanes(p, V::load(su + o), V::load(sv + o), V::load(sl + o), b, o);
    finish(p, b, m, out + 4 * i);
  }
}
