// The reference cache's key: the same inputs give the same file, any changed input a different one, and
// every shipped scene (imported models with embedded images included) can be keyed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/support/test_paths.h"
#include "texture/image/image.h"
#include "tracer/render/reference_cache.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

RenderOptions reference_options(const SceneDescription& s) {
  RenderOptions o = options_from_scene(s);
  o.reference = true;
  o.spp = 16;
  return o;
}

TEST(ReferenceCache, EveryShippedSceneHasAKeyNamedAfterIt) {
  for (const auto& e : fs::directory_iterator(fs::path(test::source_dir()) / "scenes")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const SceneDescription s = load_scene_file(e.path().string());
    std::string path;
    ASSERT_NO_THROW(path = reference_cache_path("refs", s, reference_options(s)));
    EXPECT_EQ(fs::path(path).filename().string().rfind(e.path().stem().string() + "-", 0), 0u) << path;
    EXPECT_EQ(path, reference_cache_path("refs", s, reference_options(s)));  // deterministic
  }
}

TEST(ReferenceCache, ResolutionSamplesAndSeedChangeTheKey) {
  const SceneDescription s = load_scene_file(test::source_dir() + "/scenes/checker-plane.json");
  const RenderOptions base = reference_options(s);
  const std::string key = reference_cache_path("refs", s, base);
  RenderOptions o = base;
  o.width += 1;
  EXPECT_NE(reference_cache_path("refs", s, o), key);
  o = base;
  o.spp *= 2;
  EXPECT_NE(reference_cache_path("refs", s, o), key);
  o = base;
  o.seed += 1;
  EXPECT_NE(reference_cache_path("refs", s, o), key);
}

// A texture file's bytes are part of the key: rewriting the image invalidates the reference.
TEST(ReferenceCache, AChangedTextureFileChangesTheKey) {
  const std::string dir = test::scratch_dir() + "/refcache";
  fs::create_directories(dir);
  auto write_pgm = [&](unsigned char value) {
    std::ofstream(dir + "/tex.pgm", std::ios::binary) << "P5\n2 2\n255\n" << std::string(4, char(value));
  };
  std::ofstream(dir + "/scene.json") << R"({
    "camera": {"type": "perspective", "eye": [0, 0, 3], "look_at": [0, 0, 0]},
    "film": {"width": 8, "height": 8},
    "textures": [{"name": "t", "type": "image", "file": "tex.pgm"}],
    "materials": [{"name": "m", "type": "diffuse", "texture": "t"}],
    "shapes": [{"type": "quad", "material": "m"}],
    "lights": [{"type": "ambient", "intensity": 1}]
  })";
  write_pgm(10);
  const SceneDescription a = load_scene_file(dir + "/scene.json");
  const std::string before = reference_cache_path("refs", a, reference_options(a));
  write_pgm(200);
  const SceneDescription b = load_scene_file(dir + "/scene.json");
  EXPECT_NE(reference_cache_path("refs", b, reference_options(b)), before);
}

// Images embedded in a model are keyed by their decoded texels.
TEST(ReferenceCache, EmbeddedTexelsArePartOfTheKey) {
  SceneDescription s = load_scene_file(test::source_dir() + "/scenes/gltf-box-textured.json");
  const auto it = std::find_if(s.textures.begin(), s.textures.end(), [](const TextureDesc& t) { return t.texels; });
  ASSERT_NE(it, s.textures.end()) << "the glTF box should carry an embedded image";
  const std::string before = reference_cache_path("refs", s, reference_options(s));
  auto changed = std::make_shared<Image>(*it->texels);
  changed->texels[0].r += 0.25f;
  it->texels = changed;
  EXPECT_NE(reference_cache_path("refs", s, reference_options(s)), before);
}

}  // namespace
}  // namespace tt
