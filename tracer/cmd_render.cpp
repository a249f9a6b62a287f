// `tracer render SCENE [-o OUT]... [--filter NAME] [--spp N] [--res WxH] [--aov LIST] [--threads N]
//                      [--seed N] [--max-aniso N]`: renders a scene file into EXR and/or PNG files.
//
// Options override the scene's film settings. Without -o the image goes to out/<scene name>.exr; -o may
// be given several times (e.g. -o a.exr -o a.png), the format following each extension. Every output path
// is checked before rendering starts, so a typo costs no render time. One summary line goes to stderr at
// the end: time, rays traced, Mrays/s and the filter; a progress bar is drawn while rendering when stderr
// is a terminal.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "texture/error.h"
#include "texture/filter_registry.h"
#include "tracer/commands.h"
#include "tracer/image_output.h"
#include "tracer/model_scene.h"
#include "tracer/progress.h"
#include "tracer/render.h"
#include "tracer/scene_file.h"

namespace tt {
namespace {

struct RenderArgs {
  std::string scene;
  std::vector<std::string> outputs;
  std::string filter, res, aov;
  int spp = 0, threads = 0, max_aniso = 0;
  long long seed = -1;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void parse_resolution(const std::string& res, int& w, int& h) {
  char x = 0, extra = 0;
  std::istringstream in(res);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w <= 0 || h <= 0 || w > 65536 || h > 65536) {
    throw Error("--res: '" + res + "' is not a resolution; expected WxH with 1 <= W, H <= 65536, e.g. 640x360");
  }
}

void run_render(const RenderArgs& a) {
  // Everything that can be checked without the scene first, so a typo fails at once.
  if (!a.filter.empty()) require_filter_name(a.filter);
  int width = 0, height = 0;
  if (!a.res.empty()) parse_resolution(a.res, width, height);
  std::vector<std::string> aovs = aov_names();
  if (!a.aov.empty()) {
    aovs = a.aov == "all" ? aov_names() : a.aov == "none" ? std::vector<std::string>{} : split_list(a.aov);
    require_aov_names(aovs);
  }
  std::vector<std::string> outputs = a.outputs;
  if (outputs.empty()) outputs.push_back("out/" + std::filesystem::path(a.scene).stem().string() + ".exr");
  for (const auto& o : outputs) check_output_path(o);

  SceneDescription scene = load_scene_or_model(a.scene);
  for (const auto& w : scene.warnings) std::fprintf(stderr, "tracer: warning: %s\n", w.c_str());
  RenderOptions opt = options_from_scene(scene);
  if (!a.filter.empty()) opt.filter = a.filter;
  require_filter_name(opt.filter);
  if (a.spp > 0) opt.spp = a.spp;
  if (width > 0) {
    opt.width = width;
    opt.height = height;
  }
  if (a.seed >= 0) opt.seed = uint64_t(a.seed);
  if (a.max_aniso > 0) opt.max_aniso = a.max_aniso;
  opt.threads = a.threads;
  opt.aovs = aovs;

  RenderStats stats;
  Progress progress("render", int64_t(opt.width) * opt.height);
  opt.on_progress = [&progress](long pixels) { progress.advance(pixels); };
  OutputImage img = render(scene, opt, &stats);
  progress.finish();
  for (const auto& o : outputs) write_image(o, img);

  std::string names;
  for (const auto& o : outputs) names += (names.empty() ? "" : ", ") + o;
  double mrays = stats.seconds > 0.0 ? double(stats.rays) / stats.seconds * 1e-6 : 0.0;
  std::fprintf(stderr, "render: %dx%d, %d spp, %.3f s, %llu rays, %.2f Mrays/s, filter %s -> %s\n", opt.width,
               opt.height, opt.spp, stats.seconds, (unsigned long long)stats.rays, mrays, opt.filter.c_str(),
               names.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render a scene file to EXR (colour and AOVs) and/or PNG");
  cmd->add_option("SCENE", args->scene, "scene file (JSON)")->required();
  cmd->add_option("-o,--output", args->outputs, "output file, .exr or .png; may be repeated (default out/<scene>.exr)");
  cmd->add_option("--filter", args->filter, "texture filter (default: the scene's): " + filter_names());
  cmd->add_option("--spp", args->spp, "samples per pixel (default: the scene's)")->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--res", args->res, "resolution WxH (default: the scene's)");
  cmd->add_option("--aov", args->aov, "AOVs in the EXR: all (default), none, or a comma-separated list of uv, J, lod, aniso, depth, N");
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", args->seed, "sample seed (default: the scene's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-aniso", args->max_aniso, "largest anisotropy honoured by anisotropic filters")
      ->check(CLI::Range(1, 1024));
  cmd->callback([args] { run_render(*args); });
}

}  // namespace tt
