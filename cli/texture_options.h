#pragma once
// Command-line options that every texture-reading command shares: filter, wrap, colour space, and the
// filters' own options. One place, so `lookup`, `texinfo` and `render` spell them the same way.
#include <string>

#include <CLI/CLI.hpp>

#include "texture/core/color_space.h"
#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

struct TextureCommandOptions {
  std::string filter = "trilinear";
  std::string wrap = "repeat";         // "MODE" for both axes or "U,V"
  std::string color_space = "auto";
  std::string mip_filter = "box";
  int max_aniso = 16;
  double ewa_alpha = FilterOptions{}.ewa_alpha;  // EWA Gaussian falloff exp(-alpha r^2)
  double ewa_radius = FilterOptions{}.ewa_radius;  // EWA ellipse semi-axes in pixel steps
  std::string texel_layout = "row";   // pyramid and rip-map levels: row, tiled
  std::string texel_format = "float32";  // pyramid and rip-map levels: float32, half, srgb8
  double texture_budget_mb = double(kDefaultTextureBudgetBytes >> 20);

  void add_filter_options(CLI::App& cmd);  // --filter, --wrap, --max-aniso, --ewa-alpha, --ewa-radius, --mip-filter
  void add_pyramid_options(CLI::App& cmd); // --wrap, --mip-filter, then add_storage_options (how structures are built)
  void add_storage_options(CLI::App& cmd); // --texel-layout, --texel-format
  void add_color_option(CLI::App& cmd);    // --color-space
  void add_budget_option(CLI::App& cmd);   // --texture-budget MB

  FilterOptions filter_options() const;    // throws Error for a bad --wrap, --texel-layout, --texel-format, --mip-filter
  TexelLayout layout_choice() const;       // throws Error for a bad --texel-layout
  TexelFormat format_choice() const;       // throws Error for a bad --texel-format
  ColorSpaceChoice color_choice() const;   // throws Error for a bad --color-space
  size_t budget_bytes() const;             // --texture-budget in bytes
};

// Parses "repeat" or "repeat,clamp"; throws Error naming the value and the valid modes.
WrapMode parse_wrap_mode(const std::string& text);

}  // namespace tt
