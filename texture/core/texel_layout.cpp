#include "texture/core/texel_layout.h"

namespace tt {

std::string_view to_string(TexelLayout layout) { return layout == TexelLayout::Tiled ? "tiled" : "row"; }

std::optional<TexelLayout> parse_texel_layout(std::string_view name) {
  if (name == "row") return TexelLayout::RowMajor;
  if (name == "tiled") return TexelLayout::Tiled;
  return std::nullopt;
}

}  // namespace tt
