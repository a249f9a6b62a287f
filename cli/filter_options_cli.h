#pragma once
// The command line's options for FilterOptions (texture/filters/filter_options.h): one option a field,
// shared by `lookup`, `texinfo` and `render`, so each is spelled, checked and documented once.
//
// The values shown as defaults are FilterOptions{}'s. apply() writes the options the user gave over a
// base: FilterOptions{} for lookup and texinfo, what the scene file asked for in render.
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "texture/filters/filter_options.h"

namespace tt {

class FilterOptionsCli {
 public:
  enum Group : unsigned {
    kKernel = 1,   // --max-aniso, --ewa-alpha, --ewa-radius
    kWrap = 2,     // --wrap
    kPyramid = 4,  // --mip-filter
    kStorage = 8,  // --texel-layout, --texel-format
  };
  // The base the options apply to, which the help text names as the default.
  enum class Defaults { Library, Scene };

  void add(CLI::App& cmd, unsigned groups, Defaults defaults = Defaults::Library);
  // `base` with each option given on the command line; throws Error naming the option for a bad value.
  FilterOptions apply(FilterOptions base) const;
  bool given(std::string_view option) const;  // e.g. "--mip-filter"

 private:
  using Setter = void (*)(const FilterOptionsCli&, FilterOptions&);
  struct Entry {
    CLI::Option* option;
    Setter set;
  };
  void add_entry(CLI::Option* option, Setter set) { entries_.push_back({option, set}); }

  FilterOptions values_;  // the numbers as parsed
  std::string wrap_ = "repeat", mip_filter_ = "box", texel_layout_ = "row", texel_format_ = "float32";
  std::vector<Entry> entries_;
};

// Parses "repeat" or "repeat,clamp"; throws Error naming the value and the valid modes.
WrapMode parse_wrap_mode(const std::string& text);

}  // namespace tt
