// The trilinear kernel for AVX2: 4 doubles a vector, blocks of 8 items.
// Built with -mavx2 -mfma -ffp-contract=off (texture/CMakeLists.txt); called only after the CPU check
// of texture/batch/batch_lookup.cpp.
// GCC 12's intrinsics start some results from _mm*_undefined_*(), which its -Wuninitialized reports
// at every use (GCC bug 105593); the values are fully written by the instruction.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "texture/core/log2_table.h"  // constants only: no code to share with baseline units
#include "texture/filters/simd/kernels.h"

namespace {

struct V {
  static constexpr int kLanes = 4;
  using D = __m256d;
  using I = __m128i;
  using F = __m128;
  using M = __m256d;  // all-ones lanes
  using Q = __m256i;

  static D set1(double x) { return _mm256_set1_pd(x); }
  static D load(const double* p) { return _mm256_loadu_pd(p); }
  static void store_d(double* p, D a) { _mm256_storeu_pd(p, a); }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D max(D a, D b) { return _mm256_max_pd(a, b); }
  static D floor(D a) { return _mm256_round_pd(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
  template <int P>
  static M cmp(D a, D b) {
    return _mm256_cmp_pd(a, b, P);
  }
  static M or_m(M a, M b) { return _mm256_or_pd(a, b); }
  static D select(M m, D a, D b) { return _mm256_blendv_pd(b, a, m); }  // m ? a : b
  static F cvt_d_f(D a) { return _mm256_cvtpd_ps(a); }
  static void store_f(float* p, F a) { _mm_storeu_ps(p, a); }
  static I cvt_d_i(D a) { return _mm256_cvttpd_epi32(a); }
  static D cvt_i_d(I a) { return _mm256_cvtepi32_pd(a); }

  static I set1_i(int x) { return _mm_set1_epi32(x); }
  static I iota_i() { return _mm_setr_epi32(0, 1, 2, 3); }
  static I add_i(I a, I b) { return _mm_add_epi32(a, b); }
  static I sub_i(I a, I b) { return _mm_sub_epi32(a, b); }
  static I and_i(I a, I b) { return _mm_and_si128(a, b); }
  static I srai31_i(I a) { return _mm_srai_epi32(a, 31); }
  static I cmpeq_i(I a, I b) { return _mm_cmpeq_epi32(a, b); }
  static I mullo_i(I a, I b) { return _mm_mullo_epi32(a, b); }
  static I srlv_i(I a, I count) { return _mm_srlv_epi32(a, count); }
  static I or_i(I a, I b) { return _mm_or_si128(a, b); }
  template <int k>
  static I slli_i(I a) {
    return _mm_slli_epi32(a, k);
  }
  template <int k>
  static I srli_i(I a) {
    return _mm_srli_epi32(a, k);
  }
  // The low three bits of each lane spread to the even positions (0b cba -> 0b 0c0b0a), by a table
  // look-up across lanes (vpermd reads only those bits of the index).
  static I spread3_i(I a) {
    return _mm256_castsi256_si128(
        _mm256_permutevar8x32_epi32(_mm256_setr_epi32(0, 1, 4, 5, 16, 17, 20, 21), _mm256_castsi128_si256(a)));
  }
  static I max_i(I a, I b) { return _mm_max_epi32(a, b); }
  static void store_i(int32_t* p, I a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a); }

  static Q castpd_q(D a) { return _mm256_castpd_si256(a); }
  static D castq_pd(Q a) { return _mm256_castsi256_pd(a); }
  static Q set1_q(long long x) { return _mm256_set1_epi64x(x); }
  static Q and_q(Q a, Q b) { return _mm256_and_si256(a, b); }
  static Q or_q(Q a, Q b) { return _mm256_or_si256(a, b); }
  template <int k>
  static Q srli_q(Q a) {
    return _mm256_srli_epi64(a, k);
  }
  static Q add_q(Q a, Q b) { return _mm256_add_epi64(a, b); }
  static D gather(const double* table, Q i) { return _mm256_i64gather_pd(table, i, 8); }  // table[i] lane by lane
};
using D = V::D;
using I = V::I;
using M = V::M;
using Q = V::Q;

#include "texture/filters/simd/trilinear_kernel.inc"

}  // namespace

namespace tt::simd {

void trilinear_footprints_avx2(const PyramidView& p, const double* fps, size_t n, float* out) {
  footprints(p, fps, n, out);
}

void trilinear_fields_avx2(const PyramidView& p, const FootprintFields& fps, size_t n, float* out) {
  fields(p, fps, n, out);
}

void trilinear_at_lod_avx2(const PyramidView& p, const double* u, const double* v, const double* lod, size_t n,
                           float* out) {
  at_lod(p, u, v, lod, n, out);
}

}  // namespace tt::simd
