// `tracer lookup TEXTURE --filter NAME [--wrap MODE] [--json]`: filters footprints read from standard
// input, one per line, and writes one result per line. The scripting and testing face of every filter.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "texture/measure/counted_lookup.h"
#include "texture/filters/filter_registry.h"
#include "cli/commands.h"
#include "cli/footprint_parse.h"
#include "cli/texture_options.h"

namespace tt {
namespace {

struct LookupArgs {
  std::string path;
  bool json = false;
  TextureCommandOptions tex;
};

// JSON has no infinities: an infinite lod (J zero or unbounded) is written as the string "inf"/"-inf".
nlohmann::json lod_json(double lod) {
  if (std::isnan(lod)) return nullptr;
  if (std::isinf(lod)) return lod > 0 ? "inf" : "-inf";
  return lod;
}

std::string json_line(const Texel& c, const LookupStats& s) {
  nlohmann::json levels = nlohmann::json::array();
  for (const LevelWeight& l : s.levels) {
    if (l.level_v < 0)
      levels.push_back({l.level, l.weight});
    else
      levels.push_back({l.level, l.level_v, l.weight});
  }
  nlohmann::json j = {
      {"rgba", {c.r, c.g, c.b, c.a}}, {"lod", lod_json(s.lod)}, {"levels", levels}, {"texels", s.texels}};
  // Counting mode: reads seen by fetch and distinct 64-byte lines; null for filters that read elsewhere.
  j["reads"] = s.reads < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.reads);
  j["cache_lines"] = s.cache_lines < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.cache_lines);
  return j.dump();
}

void run(const LookupArgs& a) {
  const FilterOptions opt = a.tex.filtering.apply(FilterOptions{});
  require_filter_name(a.tex.filter);  // before the (possibly slow) load
  TexturePtr tex = load_texture(a.path, a.tex.color_choice(), a.tex.budget_bytes());
  auto filter = make_filter(a.tex.filter, tex, opt);
  std::string line;
  long line_no = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    auto fp = parse_footprint_line(line, "stdin", line_no);
    if (!fp) continue;
    LookupStats stats;
    Texel c = a.json ? counted_lookup(*filter, *fp, stats) : filter->lookup(*fp, &stats);
    if (a.json)
      std::printf("%s\n", json_line(c, stats).c_str());
    else
      std::printf("%.9g %.9g %.9g %.9g\n", c.r, c.g, c.b, c.a);
  }
}

}  // namespace

void add_lookup_command(CLI::App& app) {
  auto args = std::make_shared<LookupArgs>();
  CLI::App* cmd = app.add_subcommand("lookup", "filter footprints from stdin: u v dudx dvdx dudy dvdy per line");
  cmd->add_option("TEXTURE", args->path, "image file")->required();
  cmd->add_flag("--json", args->json, "one JSON object per line: rgba, lod, levels, texels, reads, cache_lines");
  args->tex.add_filter_option(*cmd);
  args->tex.filtering.add(*cmd, FilterOptionsCli::kKernel | FilterOptionsCli::kWrap | FilterOptionsCli::kPyramid |
                                    FilterOptionsCli::kStorage);
  args->tex.add_color_option(*cmd);
  args->tex.add_budget_option(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace tt
