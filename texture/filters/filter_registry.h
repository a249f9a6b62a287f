#pragma once
// Every filter, by the name the command line, scene files and benchmarks use.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

struct FilterEntry {
  std::string name;
  std::string summary;
  bool non_negative_weights;  // true: results stay within the texels' per-channel [min, max]
  std::function<std::unique_ptr<TextureFilter>(TexturePtr, const FilterOptions&)> make;
};

const std::vector<FilterEntry>& filter_catalog();

// Comma-separated list of every name, for messages.
std::string filter_names();

// Throws Error listing the valid names unless `name` is one of them.
void require_filter_name(std::string_view name);

// Makes the named filter; throws Error listing the valid names for an unknown one.
std::unique_ptr<TextureFilter> make_filter(std::string_view name, TexturePtr tex, const FilterOptions& opt);

}  // namespace tt
