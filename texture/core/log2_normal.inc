// lod.h's log2_normal (see there), in a file of its own so that a translation unit built with another
// instruction set (texture/filters/simd/fast_read_avx2.cpp) can include the same source inside an anonymous
// namespace: its copy then has internal linkage and cannot stand in for the baseline one. Needs
// texture/core/log2_table.h and <cstring>, <cstdint>, <cstddef>.
[[gnu::always_inline]] inline double log2_normal(double x) {
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const double e = double(int64_t(bits >> 52)) - 1023.0;
  const uint64_t mantissa = (bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;
  double m;
  std::memcpy(&m, &mantissa, sizeof m);
  const size_t i = size_t(((bits >> 44) & 0xFF) + 1) >> 1;  // 0 .. 128
  const double r = m * kLog2Table.inv_c[i] - 1.0;
  const double* a = kLog2Table.a;
  const double r2 = r * r, r4 = r2 * r2;
  const double p = ((a[1] + a[2] * r) + r2 * (a[3] + a[4] * r)) + r4 * ((a[5] + a[6] * r) + r2 * a[7]);
  return (kLog2Table.log2_c[i] + e) + r * p;
}
