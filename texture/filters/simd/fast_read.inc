// The fast bilinear read (texture/filters/basic_filters.h, FastLevels), included inside an anonymous namespace by
// texture/filters/basic_filters.cpp (baseline x86-64) and texture/filters/simd/fast_read_avx2.cpp (AVX2), so that each
// has its own copy with internal linkage and neither can stand in for the other. Needs <immintrin.h> (or
// <emmintrin.h> and, with __SSE4_1__, <smmintrin.h>) and texture/filters/simd/kernels.h.
//
// A texel's four channels in one SSE register. glm's vec4 arithmetic compiles to four scalar operations
// a line; the packed ones round each lane exactly as those do (IEEE single; no fused multiply-add: both
// units are built with -ffp-contract=off), so the results are the same bits.
inline __m128 lerp(__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t)); }

// Bilinear at reduced (u, v) on a fast level: sample_bilinear_reduced's operations in its order, both axes
// at once in SSE2 lanes (the same bits: tests/texture/filters/trilinear_test.cpp compares this path with the
// general one, tests/texture/core/texel_layout_test.cpp the two layouts), without the branches other storages
// and wrap modes need. The level's tables (texture/prefilter/level_parts.h) give both rows and both columns,
// wrapped, in either layout.
inline __m128 bilinear_fast(const tt::simd::FastLevel& l, __m128d reduced) {
  // reduced in [0, 1] (repeat), [0, 2] (mirror; or a tiny negative u that gives x = -0.5 all the same) or
  // [-1, 2] (clamp), so x in [-W - 0.5, 2W - 0.5] and x0 and x0 + 1 in the tables' range; W < 2^30
  // (FastLevels::kMaxSide), so int32 lanes hold the floor and x0 + 1.
  const __m128d xy = _mm_sub_pd(_mm_mul_pd(reduced, _mm_loadu_pd(&l.width)), _mm_set1_pd(0.5));
#ifdef __SSE4_1__
  // roundpd: the floor in one instruction; x - floor(x) is the same difference as below.
  const __m128d fl = _mm_floor_pd(xy);
  const __m128i i0 = _mm_cvttpd_epi32(fl);
  const __m128 f = _mm_cvtpd_ps(_mm_sub_pd(xy, fl));  // (tx, ty, 0, 0)
#else
  const __m128i t = _mm_cvttpd_epi32(xy);  // towards zero
  const __m128d below = _mm_cmpgt_pd(_mm_cvtepi32_pd(t), xy);
  // floor: t - 1 where t > x (the mask's low words are -1 there)
  const __m128i i0 = _mm_add_epi32(t, _mm_shuffle_epi32(_mm_castpd_si128(below), _MM_SHUFFLE(3, 3, 2, 0)));
  const __m128 f = _mm_cvtpd_ps(_mm_sub_pd(xy, _mm_cvtepi32_pd(i0)));  // (tx, ty, 0, 0)
#endif
  const int x0 = _mm_cvtsi128_si32(i0), y0 = _mm_cvtsi128_si32(_mm_srli_si128(i0, 4));
  const float* row_a = l.texels + 4 * size_t(l.rows[y0]);
  const float* row_b = l.texels + 4 * size_t(l.rows[y0 + 1]);
  const size_t ca = 4 * size_t(l.cols[x0]), cb = 4 * size_t(l.cols[x0 + 1]);
  const __m128 vx = _mm_shuffle_ps(f, f, 0x00);
  const __m128 top = lerp(_mm_loadu_ps(row_a + ca), _mm_loadu_ps(row_a + cb), vx);
  const __m128 bottom = lerp(_mm_loadu_ps(row_b + ca), _mm_loadu_ps(row_b + cb), vx);
  return lerp(top, bottom, _mm_shuffle_ps(f, f, 0x55));
}
