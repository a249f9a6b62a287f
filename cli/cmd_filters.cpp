// `tracer filters [--json]`: every texture filter the other commands accept, with what it does.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "texture/filters/filter_registry.h"
#include "texture/prefilter/pyramid_kernel.h"
#include "cli/commands.h"

namespace tt {

void add_filters_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("filters", "list the texture filters and pyramid low-pass filters");
  cmd->add_flag("--json", *json, "print JSON: [{name, summary, non_negative_weights}]");
  cmd->callback([json] {
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const FilterEntry& e : filter_catalog())
        out.push_back({{"name", e.name}, {"summary", e.summary}, {"non_negative_weights", e.non_negative_weights}});
      std::cout << out.dump(2) << "\n";
      return;
    }
    for (const FilterEntry& e : filter_catalog()) std::printf("%-15s %s\n", e.name.c_str(), e.summary.c_str());
    std::printf("\npyramid low-pass filters (--mip-filter): %s\n", std::string(kPyramidKernelNames).c_str());
  });
}

}  // namespace tt
