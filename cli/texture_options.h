#pragma once
// Command-line options that every texture-reading command shares: the filter's name and options, the
// colour space, the load budget. One place, so `lookup`, `texinfo` and `render` spell them the same way.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/filter_options_cli.h"
#include "texture/core/color_space.h"
#include "texture/prefilter/texture.h"

namespace tt {

struct TextureCommandOptions {
  std::string filter = "trilinear";
  std::string color_space = "auto";
  double texture_budget_mb = double(kDefaultTextureBudgetBytes >> 20);
  FilterOptionsCli filtering;

  void add_filter_option(CLI::App& cmd);  // --filter
  void add_color_option(CLI::App& cmd);   // --color-space
  void add_budget_option(CLI::App& cmd);  // --texture-budget MB

  ColorSpaceChoice color_choice() const;  // throws Error for a bad --color-space
  size_t budget_bytes() const;            // --texture-budget in bytes
};

}  // namespace tt
