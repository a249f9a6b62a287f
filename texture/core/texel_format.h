#pragma once
// Texel storage formats: how the four linear RGBA channels of a pyramid or rip-map level are held.
//
//   float32   4 x IEEE binary32, 16 bytes a texel. Exact; the only format of the base texture and tables.
//   half      4 x IEEE binary16,  8 bytes. Rounded to nearest, ties to even; 11 significant bits, so a
//             relative error of at most 2^-11 (about 4.9e-4) for magnitudes in [2^-14, 65504].
//   srgb8     R, G, B as 8-bit sRGB codes, alpha as a linear 8-bit code, 4 bytes. Colour is quantised where
//             the eye is least sensitive to steps (the sRGB curve), alpha evenly.
//
// Filtering always happens in linear light: a fetch decodes to float (half exactly, srgb8 through a
// 256-entry table of the exact EOTF), then the filter weights and interpolates the linear values. A level
// in another format therefore gives every filter exactly what float32 storage of the rounded texels would.
//
// What a format cannot hold is clamped on encode, never turned into inf or NaN:
//   half    magnitudes above 65504 (the largest finite half) become +-65504: linear radiance that bright
//           is far outside what a texture holds, and an inf would poison every average it enters;
//   srgb8   each channel is clamped to [0, 1], the range 8-bit codes represent (an HDR texture needs half);
//   both    a NaN channel (never produced by the loaders or the pyramid) is stored as 0.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

#include <glm/vec4.hpp>

namespace tt {

enum class TexelFormat { Float32, Half, Srgb8 };

// 16 / 8 / 4.
constexpr size_t bytes_per_texel(TexelFormat f) {
  return f == TexelFormat::Float32 ? 16 : f == TexelFormat::Half ? 8 : 4;
}

// "float32" / "half" / "srgb8".
std::string_view to_string(TexelFormat format);
std::optional<TexelFormat> parse_texel_format(std::string_view name);
inline constexpr std::string_view kTexelFormatNames = "float32, half, srgb8";

// --- half ---------------------------------------------------------------------------------------------
inline constexpr float kHalfMax = 65504.0f;

// Round to nearest, ties to even, after the clamp above (so the result is always finite).
uint16_t float_to_half(float f);

// Exact (every half is a float). Handles every code, inf and NaN included, though encode never makes them.
// Written without branches (both candidates computed, one selected) so that a texel's four channels do not
// cost four mispredictions where normal and subnormal values mix.
inline float half_to_float(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000u) << 16, mag = h & 0x7fffu;
  uint32_t normal = (mag << 13) + 0x38000000u;       // exponent rebiased from 15 to 127
  if (mag >= 0x7c00u) normal += 0x38000000u;         // inf / NaN: exponent 31 -> 255
  const float sub = float(int32_t(mag)) * 0x1p-24f;  // zero and subnormal: mant * 2^-24, exact and normal
  uint32_t sub_bits;
  std::memcpy(&sub_bits, &sub, 4);
  const uint32_t bits = (mag < 0x400u ? sub_bits : normal) | sign;
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Four texels of four halves each (decode_half's packing) with the F16C instruction: only where
// cpu_has_f16c() says the processor has it (the default build targets baseline x86-64, which does not).
// Same values as decode_half, which is exact; the instruction is just faster.
bool cpu_has_f16c();
void decode_half4_f16c(const uint64_t v[4], glm::vec4 out[4]);

// --- srgb8 --------------------------------------------------------------------------------------------
// The sRGB EOTF (IEC 61966-2-1), encoded value in [0, 1] to linear light, in double.
double srgb_eotf(double encoded);

// The 256 decoded values: colour[k] = EOTF(k / 255), alpha[k] = k / 255, each rounded once to float.
struct Srgb8Tables {
  std::array<float, 256> colour;
  std::array<float, 256> alpha;
};
const Srgb8Tables& srgb8_tables();

// The code whose decoded value is nearest to `linear` in the encoded domain: round(255 * OETF(x)), found
// against the exact decision points EOTF((k + 0.5) / 255), so no pow rounding can pick the wrong code.
uint8_t linear_to_srgb8(float linear);
uint8_t linear_to_alpha8(float alpha);  // round(255 a), ties up

// --- whole texels -------------------------------------------------------------------------------------
// Half: channel c in bits 16c .. 16c+15. Srgb8: channel c in byte c (R, G, B sRGB; A linear).
uint64_t encode_half(glm::vec4 t);
uint32_t encode_srgb8(glm::vec4 t);

inline glm::vec4 decode_half(uint64_t v) {
  return {half_to_float(uint16_t(v)), half_to_float(uint16_t(v >> 16)), half_to_float(uint16_t(v >> 32)),
          half_to_float(uint16_t(v >> 48))};
}
inline glm::vec4 decode_srgb8(uint32_t v, const Srgb8Tables& tab) {
  return {tab.colour[v & 0xffu], tab.colour[(v >> 8) & 0xffu], tab.colour[(v >> 16) & 0xffu], tab.alpha[v >> 24]};
}

// The float32 value `t` becomes after storage in `format` (identity for float32).
glm::vec4 round_through(glm::vec4 t, TexelFormat format);

}  // namespace tt
