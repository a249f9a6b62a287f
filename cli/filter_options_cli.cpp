#include "cli/filter_options_cli.h"

#include "texture/core/error.h"

namespace tt {

void FilterOptionsCli::add(CLI::App& cmd, unsigned groups, Defaults defaults) {
  const bool scene = defaults == Defaults::Scene;
  // Library defaults are shown by CLI11 ([16]); a scene's are named in the text instead.
  auto opt = [&](CLI::Option* o) { return scene ? o : o->capture_default_str(); };
  if (groups & kKernel) {
    add_entry(opt(cmd.add_option("--max-aniso", values_.max_aniso,
                                 std::string("anisotropic filters: largest major/minor ratio honoured") +
                                     (scene ? " (default: the scene's)" : "")))
                  ->check(CLI::Range(1, 1024)),
              [](const FilterOptionsCli& c, FilterOptions& o) { o.max_aniso = c.values_.max_aniso; });
    // alpha sets the pixel part of the Gaussian's variance, J J^T / (2 alpha) (docs/filters.md): 2 is
    // Greene-Heckbert's and OIIO's choice, 6 gives a box pixel's variance of 1/12.
    add_entry(opt(cmd.add_option("--ewa-alpha", values_.ewa_alpha,
                                 std::string("ewa: Gaussian falloff exp(-alpha r^2) on the unit ellipse") +
                                     (scene ? " (default: 2 for the box pixel filter, 4.5 for the gaussian)" : "")))
                  ->check(CLI::Range(0.25, 64.0)),
              [](const FilterOptionsCli& c, FilterOptions& o) { o.ewa_alpha = c.values_.ewa_alpha; });
    add_entry(opt(cmd.add_option("--ewa-radius", values_.ewa_radius,
                                 std::string("ewa: the ellipse's semi-axes in pixel steps (weights reach 0 there)") +
                                     (scene ? " (default: 1 for the box pixel filter, 1.5 for the gaussian)" : "")))
                  ->check(CLI::Range(0.25, 8.0)),
              [](const FilterOptionsCli& c, FilterOptions& o) { o.ewa_radius = c.values_.ewa_radius; });
  }
  if (groups & kWrap) {
    add_entry(opt(cmd.add_option("--wrap", wrap_, "wrap mode, one for both axes or U,V: repeat, clamp, mirror, black")),
              [](const FilterOptionsCli& c, FilterOptions& o) { o.wrap = parse_wrap_mode(c.wrap_); });
  }
  if (groups & kPyramid) {
    add_entry(opt(cmd.add_option(
                  "--mip-filter", mip_filter_,
                  "low-pass filter the pyramid and rip-map are built with: " + std::string(kPyramidKernelNames) +
                      (scene ? " (overrides every texture's; default: each texture's own, box unless "
                               "it names one)"
                             : ""))),
              [](const FilterOptionsCli& c, FilterOptions& o) {
                auto mf = parse_pyramid_kernel(c.mip_filter_);
                if (!mf)
                  throw Error("--mip-filter: unknown filter '" + c.mip_filter_ +
                              "' (valid: " + std::string(kPyramidKernelNames) + ")");
                o.mip_filter = *mf;
              });
  }
  if (groups & kStorage) {
    add_entry(opt(cmd.add_option("--texel-layout", texel_layout_,
                                 "texel order of pyramid and rip-map levels: row (row-major), tiled (8x8 tiles, "
                                 "Morton inside)")),
              [](const FilterOptionsCli& c, FilterOptions& o) {
                auto layout = parse_texel_layout(c.texel_layout_);
                if (!layout)
                  throw Error("--texel-layout: unknown layout '" + c.texel_layout_ + "' (valid: row, tiled)");
                o.texel_layout = *layout;
              });
    add_entry(opt(cmd.add_option("--texel-format", texel_format_,
                                 "storage of pyramid and rip-map levels: float32 (16 bytes a texel), half (8), srgb8 "
                                 "(4: sRGB colour, linear alpha); filtering stays in linear light. Applies to "
                                 "mip-nearest, trilinear, aniso, ewa, ripmap; point, bilinear, reference, sat, "
                                 "sat-tent and oiio-* read their own storage")),
              [](const FilterOptionsCli& c, FilterOptions& o) {
                auto format = parse_texel_format(c.texel_format_);
                if (!format)
                  throw Error("--texel-format: unknown format '" + c.texel_format_ +
                              "' (valid: " + std::string(kTexelFormatNames) + ")");
                o.texel_format = *format;
              });
  }
}

FilterOptions FilterOptionsCli::apply(FilterOptions base) const {
  for (const Entry& e : entries_)
    if (e.option->count() > 0) e.set(*this, base);
  return base;
}

bool FilterOptionsCli::given(std::string_view option) const {
  for (const Entry& e : entries_)
    if (e.option->check_name(std::string(option))) return e.option->count() > 0;
  return false;
}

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

}  // namespace tt
