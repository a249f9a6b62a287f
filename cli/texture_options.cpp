#include "cli/texture_options.h"

#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"

namespace tt {

void TextureCommandOptions::add_filter_option(CLI::App& cmd) {
  cmd.add_option("--filter", filter, "texture filter (" + filter_names() + ")")->capture_default_str();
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

ColorSpaceChoice TextureCommandOptions::color_choice() const {
  auto c = parse_color_space(color_space);
  if (!c) throw Error("--color-space: unknown value '" + color_space + "' (valid: auto, linear, srgb)");
  return *c;
}

}  // namespace tt
