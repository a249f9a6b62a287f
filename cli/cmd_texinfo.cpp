// `tracer texinfo TEXTURE [--json]`: what a texture is and what every structure built from it costs.
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "texture/measure/structure_info.h"
#include "texture/prefilter/texture.h"
#include "cli/commands.h"
#include "cli/texture_options.h"

namespace tt {
namespace {

struct TexinfoArgs {
  std::string path;
  bool json = false;
  TextureCommandOptions tex;
};

// What --texel-format changes: the storage of pyramid and rip-map levels, nothing else.
constexpr const char* kFormatScope =
    "pyramid and rip-map levels; the base and the sat / sat-tent tables keep their own storage";

nlohmann::json to_json(const Texture& t, const std::vector<StructureInfo>& structures, TexelFormat format) {
  const TextureInfo& info = t.info();
  nlohmann::json j = {{"file", info.source},
                      {"width", t.width()},
                      {"height", t.height()},
                      {"channels", info.channels},
                      {"source_type", info.source_type},
                      {"color_space", std::string(to_string(info.color_space))},
                      {"storage", {{"type", "float32"}, {"channels", 4}, {"bytes_per_texel", kBytesPerTexel}}},
                      {"level_storage",
                       {{"type", std::string(to_string(format))},
                        {"channels", 4},
                        {"bytes_per_texel", bytes_per_texel(format)},
                        {"applies_to", kFormatScope}}}};
  const double base = double(structures.front().bytes);
  for (const StructureInfo& s : structures) {
    nlohmann::json images = nlohmann::json::array();
    for (auto [w, h] : s.images) images.push_back({w, h});
    j["structures"].push_back(
        {{"name", s.name},
         {"bytes", s.bytes},
         {"entries", s.texels},
         {"element", s.element},
         {"bytes_per_entry", s.entry_bytes ? nlohmann::json(s.entry_bytes) : nlohmann::json(nullptr)},
         {"ratio", double(s.bytes) / base},
         {"build_ms", s.build_ms},
         {"images", images}});
  }
  return j;
}

void print_text(const Texture& t, const std::vector<StructureInfo>& structures, TexelFormat format) {
  const TextureInfo& info = t.info();
  std::printf("texture   %s\n", info.source.c_str());
  std::printf("size      %d x %d, %d channel%s, %s, %s%s\n", t.width(), t.height(), info.channels,
              info.channels == 1 ? "" : "s", info.source_type.c_str(), std::string(to_string(info.color_space)).c_str(),
              info.color_space == ColorSpace::SRGB ? " (decoded to linear on load)" : "");
  std::printf("storage   float32 RGBA, %zu bytes per texel\n", kBytesPerTexel);
  std::printf("levels    %s RGBA, %zu bytes per texel (--texel-format: %s)\n", std::string(to_string(format)).c_str(),
              bytes_per_texel(format), kFormatScope);
  const double base = double(structures.front().bytes);
  for (const StructureInfo& s : structures) {
    std::printf("%-9s %12zu bytes  %6.4fx base  %zu entries of %s in %zu image%s", s.name.c_str(), s.bytes,
                double(s.bytes) / base, s.texels, s.element.c_str(), s.images.size(), s.images.size() == 1 ? "" : "s");
    if (s.build_ms > 0.0) std::printf(", built in %.3f ms", s.build_ms);
    std::printf("\n");
    if (s.images.size() > 1) {
      std::string line = "          ";
      for (size_t i = 0; i < s.images.size(); ++i) {
        line += std::to_string(s.images[i].first) + "x" + std::to_string(s.images[i].second);
        line += i + 1 < s.images.size() ? " " : "";
      }
      std::printf("%s\n", line.c_str());
    }
  }
}

}  // namespace

void add_texinfo_command(CLI::App& app) {
  auto args = std::make_shared<TexinfoArgs>();
  CLI::App* cmd = app.add_subcommand("texinfo", "describe a texture and the structures built from it");
  cmd->add_option("TEXTURE", args->path, "image file")->required();
  cmd->add_flag("--json", args->json, "print JSON");
  args->tex.add_color_option(*cmd);
  args->tex.add_budget_option(*cmd);
  args->tex.filtering.add(*cmd, FilterOptionsCli::kWrap | FilterOptionsCli::kPyramid | FilterOptionsCli::kStorage);
  cmd->callback([args] {
    const FilterOptions opt = args->tex.filtering.apply(FilterOptions{});
    TexturePtr t = load_texture(args->path, args->tex.color_choice(), args->tex.budget_bytes());
    auto structures = describe_structures(*t, opt);
    if (args->json)
      std::cout << to_json(*t, structures, opt.texel_format).dump(2) << "\n";
    else
      print_text(*t, structures, opt.texel_format);
  });
}

}  // namespace tt
