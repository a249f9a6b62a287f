#include "tracer/render/reference_cache.h"

#include <filesystem>

#include "tracer/render/input_hash.h"

namespace tt {
namespace {

constexpr int kReferenceRulesVersion = 1;

}  // namespace

std::string reference_cache_path(const std::string& cache_dir, const SceneDescription& scene,
                                 const RenderOptions& opt) {
  Fnv1a f;
  f.text("reference v" + std::to_string(kReferenceRulesVersion));
  hash_scene_inputs(f, scene);
  f.text(std::to_string(opt.width) + "x" + std::to_string(opt.height) + " spp " + std::to_string(opt.spp) + " seed " +
         std::to_string(opt.seed) + " depth " + std::to_string(scene.film.max_depth));
  // Only a non-default filter joins the key, so the box references cached before it existed stay valid.
  if (opt.pixel_filter != PixelFilter::Box) f.text("pixel filter " + std::string(to_string(opt.pixel_filter)));
  for (const std::string& a : opt.aovs) f.text(a);
  const std::string stem = std::filesystem::path(scene.file).stem().string();
  return (std::filesystem::path(cache_dir) / (stem + "-" + f.hex() + ".exr")).string();
}

std::optional<OutputImage> read_cached_reference(const std::string& path, const RenderOptions& opt,
                                                 const std::vector<std::string>& channels) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  OutputImage img = read_image(path);
  if (img.width != opt.width || img.height != opt.height || img.channels != channels) return std::nullopt;
  return img;
}

}  // namespace tt
