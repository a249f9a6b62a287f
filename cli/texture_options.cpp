#include "cli/texture_options.h"

#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"

namespace tt {

void TextureCommandOptions::add_filter_options(CLI::App& cmd) {
  cmd.add_option("--filter", filter, "texture filter (" + filter_names() + ")")->capture_default_str();
  cmd.add_option("--max-aniso", max_aniso, "anisotropic filters: largest major/minor ratio honoured")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  // alpha sets the pixel part of the Gaussian's variance, J J^T / (2 alpha) (docs/filters.md): 2 is
  // Greene-Heckbert's and OIIO's choice, 6 gives a box pixel's variance of 1/12.
  cmd.add_option("--ewa-alpha", ewa_alpha, "ewa: Gaussian falloff exp(-alpha r^2) on the unit ellipse")
      ->check(CLI::Range(0.25, 64.0))
      ->capture_default_str();
  cmd.add_option("--ewa-radius", ewa_radius, "ewa: the ellipse's semi-axes in pixel steps (weights reach 0 there)")
      ->check(CLI::Range(0.25, 8.0))
      ->capture_default_str();
  add_pyramid_options(cmd);
}

void TextureCommandOptions::add_pyramid_options(CLI::App& cmd) {
  cmd.add_option("--wrap", wrap, "wrap mode, one for both axes or U,V: repeat, clamp, mirror, black")
      ->capture_default_str();
  cmd.add_option("--mip-filter", mip_filter,
                 "low-pass filter the pyramid and rip-map are built with: " + std::string(kMipFilterNames))
      ->capture_default_str();
  add_storage_options(cmd);
}

void TextureCommandOptions::add_storage_options(CLI::App& cmd) {
  cmd.add_option("--texel-layout", texel_layout,
                 "texel order of pyramid and rip-map levels: row (row-major), tiled (8x8 tiles, Morton inside)")
      ->capture_default_str();
  cmd.add_option("--texel-format", texel_format,
                 "storage of pyramid and rip-map levels: float32 (16 bytes a texel), half (8), srgb8 (4: sRGB "
                 "colour, linear alpha); filtering stays in linear light. Applies to mip-nearest, trilinear, "
                 "aniso, ewa, ripmap; point, bilinear, reference, sat, sat-tent and oiio-* read their own storage")
      ->capture_default_str();
}

void TextureCommandOptions::add_color_option(CLI::App& cmd) {
  cmd.add_option("--color-space", color_space, "texture encoding: auto (integer files sRGB), linear, srgb")
      ->capture_default_str();
}

void TextureCommandOptions::add_budget_option(CLI::App& cmd) {
  // A file declares its size in a few header bytes; the budget stops a corrupt or hostile header from
  // making us allocate gigabytes before the decode fails.
  cmd.add_option("--texture-budget", texture_budget_mb,
                 "largest storage one texture may need, in MiB; larger files are refused before reading")
      ->check(CLI::Range(1.0, 1048576.0))
      ->capture_default_str();
}

size_t TextureCommandOptions::budget_bytes() const { return size_t(texture_budget_mb * 1024.0 * 1024.0); }

WrapMode parse_wrap_mode(const std::string& text) {
  auto one = [&](const std::string& s) {
    auto w = parse_wrap(s);
    if (!w) throw Error("--wrap: unknown wrap mode '" + s + "' (valid: repeat, clamp, mirror, black)");
    return *w;
  };
  auto comma = text.find(',');
  if (comma == std::string::npos) {
    Wrap w = one(text);
    return {w, w};
  }
  return {one(text.substr(0, comma)), one(text.substr(comma + 1))};
}

FilterOptions TextureCommandOptions::filter_options() const {
  FilterOptions o;
  o.wrap = parse_wrap_mode(wrap);
  o.max_aniso = max_aniso;
  o.ewa_alpha = ewa_alpha;
  o.ewa_radius = ewa_radius;
  o.texel_layout = layout_choice();
  o.texel_format = format_choice();
  auto mf = parse_mip_filter(mip_filter);
  if (!mf) throw Error("--mip-filter: unknown filter '" + mip_filter + "' (valid: " + std::string(kMipFilterNames) + ")");
  o.mip_filter = *mf;
  return o;
}

TexelLayout TextureCommandOptions::layout_choice() const {
  auto layout = parse_texel_layout(texel_layout);
  if (!layout) throw Error("--texel-layout: unknown layout '" + texel_layout + "' (valid: row, tiled)");
  return *layout;
}

TexelFormat TextureCommandOptions::format_choice() const {
  auto format = parse_texel_format(texel_format);
  if (!format)
    throw Error("--texel-format: unknown format '" + texel_format + "' (valid: " + std::string(kTexelFormatNames) + ")");
  return *format;
}

ColorSpaceChoice TextureCommandOptions::color_choice() const {
  auto c = parse_color_space(color_space);
  if (!c) throw Error("--color-space: unknown value '" + color_space + "' (valid: auto, linear, srgb)");
  return *c;
}

}  // namespace tt
