#pragma once
// Colour encodings. Everything inside the texture library is linear light; sRGB exists only at the
// edges: 8- and 16-bit files are decoded on load, PNG output is encoded on write.
#include <optional>
#include <string_view>

namespace tt {

enum class ColorSpace { Linear, SRGB };

// What the user asked for when loading: Auto means "integer files are sRGB, float files are linear".
enum class ColorSpaceChoice { Auto, Linear, SRGB };

std::optional<ColorSpaceChoice> parse_color_space(std::string_view name);  // "auto" | "linear" | "srgb"
std::string_view to_string(ColorSpace cs);

// The IEC 61966-2-1 transfer functions (piecewise: linear toe, then a 2.4 power).
float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);

}  // namespace tt
