#include "texture/core/color_space.h"

#include <cmath>

namespace tt {

std::optional<ColorSpaceChoice> parse_color_space(std::string_view name) {
  if (name == "auto") return ColorSpaceChoice::Auto;
  if (name == "linear") return ColorSpaceChoice::Linear;
  if (name == "srgb") return ColorSpaceChoice::SRGB;
  return std::nullopt;
}

std::string_view to_string(ColorSpace cs) { return cs == ColorSpace::SRGB ? "srgb" : "linear"; }

float srgb_to_linear(float c) {
  if (c <= 0.04045f) return c / 12.92f;
  return std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
  if (c <= 0.0031308f) return 12.92f * c;
  return 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace tt
