#include "tracer/reference_cache.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "texture/error.h"
#include "texture/image.h"

namespace tt {
namespace {

constexpr int kReferenceRulesVersion = 1;

struct Fnv1a {
  uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 0x100000001b3ull;
  }
  void text(const std::string& s) {
    bytes(s.data(), s.size());
    bytes("\0", 1);  // separates fields so "ab" + "c" differs from "a" + "bc"
  }
  void file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot read it to key the reference cache");
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text(path);
    text(data);
  }
};

}  // namespace

std::string reference_cache_path(const std::string& cache_dir, const SceneDescription& scene, const RenderOptions& opt) {
  Fnv1a f;
  f.text("reference v" + std::to_string(kReferenceRulesVersion));
  f.file(scene.file);
  std::set<std::string> inputs;  // sorted and unique: the key does not depend on declaration order
  for (const TextureDesc& t : scene.textures) {
    // Texels decoded from inside a model (a .glb's images) have no file of their own: their bytes are the
    // input. Their `file` only names them in messages.
    if (t.texels)
      f.bytes(t.texels->texels.data(), t.texels->texels.size() * sizeof(Texel));
    else if (t.kind == TextureDesc::Kind::Image && !t.file.empty())
      inputs.insert(t.file);
  }
  for (const ShapeDesc& s : scene.shapes)
    if (!s.file.empty()) inputs.insert(s.file);
  for (const std::string& p : inputs) f.file(p);
  f.text(std::to_string(opt.width) + "x" + std::to_string(opt.height) + " spp " + std::to_string(opt.spp) +
         " seed " + std::to_string(opt.seed) + " depth " + std::to_string(scene.film.max_depth));
  for (const std::string& a : opt.aovs) f.text(a);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  const std::string stem = std::filesystem::path(scene.file).stem().string();
  return (std::filesystem::path(cache_dir) / (stem + "-" + hex + ".exr")).string();
}

std::optional<OutputImage> read_cached_reference(const std::string& path, const RenderOptions& opt,
                                                 const std::vector<std::string>& channels) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  OutputImage img = read_image(path);
  if (img.width != opt.width || img.height != opt.height || img.channels != channels) return std::nullopt;
  return img;
}

}  // namespace tt
