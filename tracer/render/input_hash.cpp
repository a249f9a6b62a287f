#include "tracer/render/input_hash.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>

#include "texture/core/error.h"
#include "texture/image/image.h"

namespace tt {

void Fnv1a::bytes(const void* p, size_t n) {
  const auto* c = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 0x100000001b3ull;
}

void Fnv1a::text(const std::string& s) {
  bytes(s.data(), s.size());
  bytes("\0", 1);
}

void Fnv1a::file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read it to key the render (reference cache, crop identity)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text(path);
  text(data);
}

std::string Fnv1a::hex() const {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

void hash_scene_inputs(Fnv1a& f, const SceneDescription& scene) {
  f.file(scene.file);
  std::set<std::string> inputs;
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
}

}  // namespace tt
