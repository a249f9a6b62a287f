#include "texture/core/texel_format.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <immintrin.h>
#define TT_HAVE_F16C_PATH 1
#endif

namespace tt {

std::string_view to_string(TexelFormat format) {
  switch (format) {
    case TexelFormat::Half: return "half";
    case TexelFormat::Srgb8: return "srgb8";
    default: return "float32";
  }
}

std::optional<TexelFormat> parse_texel_format(std::string_view name) {
  if (name == "float32") return TexelFormat::Float32;
  if (name == "half") return TexelFormat::Half;
  if (name == "srgb8") return TexelFormat::Srgb8;
  return std::nullopt;
}

uint16_t float_to_half(float f) {
  if (std::isnan(f)) f = 0.0f;
  f = std::clamp(f, -kHalfMax, kHalfMax);
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const auto sign = uint16_t((x >> 16) & 0x8000u);
  x &= 0x7fffffffu;
  if (x >= 0x38800000u) {  // |f| >= 2^-14: a normal half; drop 13 mantissa bits
    // Adding 0xfff plus the lowest kept bit rounds to nearest, ties to even; a carry out of the mantissa
    // moves into the exponent, which is again the right encoding (the clamp keeps it below inf).
    x += 0x0fffu + ((x >> 13) & 1u);
    return uint16_t(sign | ((x - 0x38000000u) >> 13));  // 0x38000000: exponent bias 127 - 15, shifted
  }
  if (x <= 0x33000000u) return sign;  // |f| <= 2^-25, half the smallest subnormal: rounds (ties) to 0
  // Subnormal half: |f| / 2^-24 rounded to an integer. |f| = m 2^(e - 150), so the quotient is m >> (126 - e).
  const uint32_t e = x >> 23, m = (x & 0x7fffffu) | 0x800000u;
  const uint32_t shift = 126u - e;  // 14 .. 24
  uint32_t q = m >> shift;
  const uint32_t rest = m & ((1u << shift) - 1u), tie = 1u << (shift - 1u);
  if (rest > tie || (rest == tie && (q & 1u))) ++q;  // q may reach 0x400: the smallest normal, correctly
  return uint16_t(sign | q);
}

#ifdef TT_HAVE_F16C_PATH
bool cpu_has_f16c() {
  static const bool yes = [] {
    // F16C is a VEX instruction, so it needs the OS to save the AVX state too; __builtin_cpu_supports("avx")
    // checks that (XGETBV). The F16C bit itself is read with CPUID leaf 1 (ECX bit 29): clang 14's
    // __builtin_cpu_supports does not know the name "f16c".
    __builtin_cpu_init();  // may run before the runtime's own constructors
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return false;
    return __builtin_cpu_supports("avx") != 0 && (ecx & bit_F16C) != 0;
  }();
  return yes;
}

[[gnu::target("f16c")]] void decode_half4_f16c(const uint64_t v[4], glm::vec4 out[4]) {
  for (int k = 0; k < 4; ++k) _mm_storeu_ps(&out[k].x, _mm_cvtph_ps(_mm_cvtsi64_si128(int64_t(v[k]))));
}
#else
bool cpu_has_f16c() { return false; }
void decode_half4_f16c(const uint64_t v[4], glm::vec4 out[4]) {
  for (int k = 0; k < 4; ++k) out[k] = decode_half(v[k]);
}
#endif

double srgb_eotf(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

namespace {

struct Srgb8Encoder {
  Srgb8Tables tables;
  std::array<double, 255> boundary;  // boundary[k]: linear value halfway (in the encoded domain) to code k + 1
  Srgb8Encoder() {
    for (int k = 0; k < 256; ++k) {
      tables.colour[size_t(k)] = float(srgb_eotf(k / 255.0));
      tables.alpha[size_t(k)] = float(k) / 255.0f;  // one correctly rounded division
    }
    for (int k = 0; k < 255; ++k) boundary[size_t(k)] = srgb_eotf((k + 0.5) / 255.0);
  }
};

const Srgb8Encoder& encoder() {
  static const Srgb8Encoder e;
  return e;
}

}  // namespace

const Srgb8Tables& srgb8_tables() { return encoder().tables; }

uint8_t linear_to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // negative, zero and NaN
  const auto& b = encoder().boundary;
  // The code is the number of decision points at or below x (a value exactly on one goes up).
  return uint8_t(std::upper_bound(b.begin(), b.end(), double(linear)) - b.begin());
}

uint8_t linear_to_alpha8(float alpha) {
  if (!(alpha > 0.0f)) return 0;
  if (alpha >= 1.0f) return 255;
  return uint8_t(std::floor(double(alpha) * 255.0 + 0.5));  // exact in double: 24 x 8 bits
}

uint64_t encode_half(glm::vec4 t) {
  uint64_t v = 0;
  for (int c = 0; c < 4; ++c) v |= uint64_t(float_to_half(t[c])) << (16 * c);
  return v;
}

uint32_t encode_srgb8(glm::vec4 t) {
  return uint32_t(linear_to_srgb8(t.r)) | uint32_t(linear_to_srgb8(t.g)) << 8 | uint32_t(linear_to_srgb8(t.b)) << 16 |
         uint32_t(linear_to_alpha8(t.a)) << 24;
}

glm::vec4 round_through(glm::vec4 t, TexelFormat format) {
  switch (format) {
    case TexelFormat::Half: return decode_half(encode_half(t));
    case TexelFormat::Srgb8: return decode_srgb8(encode_srgb8(t), srgb8_tables());
    default: return t;
  }
}

}  // namespace tt
