#pragma once
// kW doubles at a time for the packet path's lane kernels (tracer/packets/lane_kernels.inc), in GCC's vector
// extensions: +, -, *, / and comparisons act lane by lane with IEEE rounding, so a loop written with them
// gives every lane the bits of the same scalar expression (the kernels are built with -ffp-contract=off:
// no multiply and add may fuse). kW is 8 where the file is compiled for AVX-512, 4 for AVX2, else 2 (SSE2
// on baseline x86-64); ray_lanes.h's kMaxLaneWidth is the widest. Comparisons give masks (all ones or
// zeros a lane); select() picks by them. Only builtins and always-inline functions here: this header is
// compiled with AVX2 and with AVX-512 in their own translation units, and nothing of it may reach baseline
// code as an out-of-line copy.
#include <cstdint>

namespace tt::lanes {

#if defined(__AVX512F__)
inline constexpr int kW = 8;
#elif defined(__AVX2__)
inline constexpr int kW = 4;
#else
inline constexpr int kW = 2;
#endif

typedef double DV __attribute__((vector_size(8 * kW)));
typedef int64_t MV __attribute__((vector_size(8 * kW)));   // a comparison's mask (the type GCC gives it)
typedef uint64_t UV __attribute__((vector_size(8 * kW)));  // hash states (sampling.h's mix64, lane by lane)

[[gnu::always_inline]] inline DV load(const double* p) {
  DV v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(double* p, DV v) { __builtin_memcpy(p, &v, sizeof v); }
// (Not DV{} + x: 0 + -0 is +0.)
[[gnu::always_inline]] inline DV splat(double x) {
  DV v;
  for (int k = 0; k < kW; ++k) v[k] = x;
  return v;
}
[[gnu::always_inline]] inline DV select(MV m, DV a, DV b) { return m ? a : b; }
[[gnu::always_inline]] inline DV sqrt(DV x) {
  DV r;
  for (int k = 0; k < kW; ++k) r[k] = __builtin_sqrt(x[k]);
  return r;
}
[[gnu::always_inline]] inline DV abs(DV x) {
  MV bits;
  __builtin_memcpy(&bits, &x, sizeof bits);
  bits &= MV{} + 0x7fffffffffffffffLL;
  __builtin_memcpy(&x, &bits, sizeof x);
  return x;
}
// std::isfinite, lane by lane: |x| <= DBL_MAX fails for NaN and +-inf.
[[gnu::always_inline]] inline MV finite(DV x) { return abs(x) <= splat(__DBL_MAX__); }
[[gnu::always_inline]] inline MV finite3(DV x, DV y, DV z) { return finite(x) & finite(y) & finite(z); }
[[gnu::always_inline]] inline void store_mask(bool* out, MV m) {
  for (int k = 0; k < kW; ++k) out[k] = m[k] != 0;
}
[[gnu::always_inline]] inline MV load_mask(const bool* in) {
  MV m;
  for (int k = 0; k < kW; ++k) m[k] = -int64_t(in[k]);
  return m;
}

[[gnu::always_inline]] inline UV splat_u(uint64_t x) {
  UV v;
  for (int k = 0; k < kW; ++k) v[k] = x;
  return v;
}
// sampling.h's mix64 lane by lane (wrapping 64-bit integer arithmetic, so the same bits).
[[gnu::always_inline]] inline UV mix64(UV z) {
  z += splat_u(0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * splat_u(0xbf58476d1ce4e5b9ull);
  z = (z ^ (z >> 27)) * splat_u(0x94d049bb133111ebull);
  return z ^ (z >> 31);
}
// double(z >> 11) * 2^-53 lane by lane (SampleRng::next): 53 bits convert exactly and the power-of-two
// scale is exact. (Used where AVX-512DQ converts 64-bit lanes in one instruction; see jitter.)
[[gnu::always_inline]] inline DV unit_from_bits(UV z) {
  return __builtin_convertvector(z >> 11, DV) * splat(0x1.0p-53);
}

}  // namespace tt::lanes
