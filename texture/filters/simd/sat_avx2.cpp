// The sat kernel (texture/filters/simd/kernels.h): box means from a summed-area table, one item at a time with
// its 4 channels in a 256-bit vector of doubles. Built with -mavx2 -mfma -ffp-contract=off
// (texture/CMakeLists.txt); called only after the CPU check of texture/batch/batch_lookup.cpp.
//
// The scalar path (SummedAreaTable::box_mean) splits each axis into integer intervals and takes exact
// integer box differences before weighting them; this kernel interpolates the table at the four corners
// instead (4 node reads each, 16 in all, against the scalar path's 36), taking the differences of
// neighbouring nodes exactly in double (entries below 2^52) and rounding once per product. The two
// differ by rounding in double, ~1e-16 of the table's largest entry over the box's area: for a 1024^2
// texture at most ~1e-10 of a texel value, far below a float32 ulp (6e-8 at 1).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "texture/filters/simd/kernels.h"

namespace {

// Non-negative integers below 2^52 to double, exactly: 2^52 + x has x in its mantissa.
__m256d u64_to_double(__m256i x) {
  const __m256d magic = _mm256_set1_pd(4503599627370496.0);
  return _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(x, _mm256_castpd_si256(magic))), magic);
}

__m256d node(const tt::simd::SatView& t, int i, int j) {
  const size_t at = (size_t(j) * size_t(t.width + 1) + size_t(i)) * 4;
  switch (t.kind) {
    case 0:
      return u64_to_double(_mm256_cvtepu32_epi64(
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(static_cast<const uint32_t*>(t.nodes) + at))));
    case 1:
      return u64_to_double(
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(static_cast<const uint64_t*>(t.nodes) + at)));
    default: return _mm256_loadu_pd(static_cast<const double*>(t.nodes) + at);
  }
}

__m256d lerp(__m256d a, __m256d b, __m256d s) { return _mm256_add_pd(a, _mm256_mul_pd(_mm256_sub_pd(b, a), s)); }

// Node index and fraction along one axis of n texels, x in [0, n] (sat_axis.h's inside1).
void locate(double x, int n, int& i, double& s) {
  const double fl = double(int64_t(x));  // x >= 0: truncation is floor
  i = fl < double(n - 1) ? int(fl) : n - 1;
  s = x - double(i);
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
}

// The integral of the texture over [0, x] x [0, y]: the table interpolated bilinearly.
__m256d prefix(const tt::simd::SatView& t, double x, double y) {
  int i, j;
  double s, r;
  locate(x, t.width, i, s);
  locate(y, t.height, j, r);
  const __m256d sv = _mm256_set1_pd(s);
  const __m256d low = lerp(node(t, i, j), node(t, i + 1, j), sv);
  const __m256d high = lerp(node(t, i, j + 1), node(t, i + 1, j + 1), sv);
  return lerp(low, high, _mm256_set1_pd(r));
}

}  // namespace

namespace tt::simd {

void sat_boxes_avx2(const SatView& t, const double* x1, const double* x2, const double* y1, const double* y2, size_t n,
                    float* out) {
  const __m256d offset = _mm256_loadu_pd(t.offset), inv_scale = _mm256_set1_pd(1.0 / t.scale);
  for (size_t k = 0; k < n; ++k) {
    const __m256d sum = _mm256_add_pd(_mm256_sub_pd(prefix(t, x2[k], y2[k]), prefix(t, x1[k], y2[k])),
                                      _mm256_sub_pd(prefix(t, x1[k], y1[k]), prefix(t, x2[k], y1[k])));
    const double area = (x2[k] - x1[k]) * (y2[k] - y1[k]);
    const __m256d mean = _mm256_add_pd(_mm256_div_pd(_mm256_mul_pd(sum, inv_scale), _mm256_set1_pd(area)), offset);
    _mm_storeu_ps(out + 4 * k, _mm256_cvtpd_ps(mean));
  }
}

}  // namespace tt::simd
