#pragma once
// The constants of the lod's log2 (texture/core/lod.h and texture/filters/simd/trilinear_kernel.inc,
// both log2_normal), made by the compiler so that every translation unit, the AVX ones included, reads the
// same bits and no code is emitted: the generator is consteval, the table an inline constexpr variable.
//
// x = 2^e m with m in [1, 2); i = m's first 8 fraction bits rounded to 7, so c_i = 1 + i / 128 lies within
// 1/256 of m and r = m / c_i - 1 is within 2^-8 of 0. Then log2 x = e + log2 c_i + log2(1 + r), the last
// by the series of ln(1 + r) through r^7 over ln 2 (the next term, r^8 / (8 ln 2), is below 2^-66).
// Entry 0 (c = 1) and entry 128 (c = 2) are exact, so powers of two give their exponent exactly.
#include <limits>

namespace tt {

struct Log2Table {
  double inv_c[129];   // 1 / c_i, rounded once
  double log2_c[129];  // log2 c_i, rounded once
  double a[8];         // a[k] = (-1)^(k+1) / (k ln 2): log2(1 + r) = r (a1 + a2 r + ... + a7 r^6)
};

namespace detail {

static_assert(std::numeric_limits<long double>::digits >= 64,
              "the table's generator needs an x87 extended long double to round its entries once");

// ln 2 and ln c for c in [1, 2] in long double (64-bit significand): the atanh series of
// s = (c - 1) / (c + 1) <= 1/3 to 1e-24, so each double below is the correctly rounded value except
// where the exact one lies within ~1e-19 of a rounding boundary.
consteval long double ln_near_one(long double c) {
  const long double s = (c - 1.0L) / (c + 1.0L), z = s * s;
  long double term = s, sum = 0.0L;
  for (int k = 0; k < 60; ++k) {
    sum += term / (2 * k + 1);
    term *= z;
  }
  return 2.0L * sum;
}

consteval Log2Table make_log2_table() {
  Log2Table t{};
  const long double ln2 = ln_near_one(2.0L);
  for (int i = 0; i <= 128; ++i) {
    const long double c = 1.0L + i / 128.0L;
    t.inv_c[i] = double(1.0L / c);
    t.log2_c[i] = i == 0 ? 0.0 : i == 128 ? 1.0 : double(ln_near_one(c) / ln2);
  }
  for (int k = 1; k < 8; ++k) t.a[k] = double((k % 2 ? 1.0L : -1.0L) / (k * ln2));
  return t;
}

}  // namespace detail

inline constexpr Log2Table kLog2Table = detail::make_log2_table();

}  // namespace tt
