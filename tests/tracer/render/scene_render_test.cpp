// Every scene in scenes/ renders at a tiny size with every channel finite, through every filter on the
// grazing checker plane (the scene that makes the most degenerate footprints).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/support/test_paths.h"
#include "texture/filters/filter_registry.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

long nonfinite_values(const OutputImage& img) {
  long bad = 0;
  for (float v : img.data) bad += !std::isfinite(v);
  return bad;
}

RenderOptions tiny(const SceneDescription& s) {
  RenderOptions o = options_from_scene(s);
  o.width = 32;
  o.height = 24;
  o.spp = std::min(o.spp, 2);
  return o;
}

TEST(SceneRender, EveryShippedSceneRendersFinite) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(test::source_dir()) / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    SceneDescription s = load_scene_file(entry.path().string());
    RenderStats stats;
    OutputImage img = render(s, tiny(s), &stats);
    EXPECT_EQ(nonfinite_values(img), 0) << entry.path();
    EXPECT_EQ(stats.nonfinite, 0) << entry.path();
    EXPECT_GE(stats.rays, uint64_t(32 * 24)) << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 2);  // default.json and checker-plane.json at least
}

TEST(SceneRender, EveryFilterOnTheGrazingCheckerPlaneAndTheDefaultScene) {
  for (const char* name : {"checker-plane.json", "default.json"}) {
    SceneDescription s = load_scene_file((fs::path(test::source_dir()) / "scenes" / name).string());
    for (const FilterEntry& f : filter_catalog()) {
      RenderOptions o = tiny(s);
      o.width = 16;
      o.height = 16;
      o.spp = 1;
      o.filter = f.name;
      EXPECT_EQ(nonfinite_values(render(s, o)), 0) << name << " with " << f.name;
    }
  }
}

// A texture's own mip_filter builds its pyramid; the render's mip_filter is only the default of textures
// that name none. The zone plate minified on a tilted plane reads coarse levels everywhere, so the
// filter that built them must show in the pixels.
TEST(SceneRender, PerTextureMipFilterBuildsThatTexturesPyramid) {
  SceneDescription s = load_scene_file((fs::path(test::source_dir()) / "scenes" / "zone-plate.json").string());
  ASSERT_FALSE(s.textures.empty());
  RenderOptions o = tiny(s);
  o.spp = 1;
  o.filter = "trilinear";
  o.aovs = {};
  const OutputImage box = render(s, o);
  o.filtering.mip_filter = PyramidKernel::Lanczos3;  // the default of textures that name none
  const OutputImage by_default = render(s, o);
  o.filtering.mip_filter = PyramidKernel::Box;
  for (TextureDesc& t : s.textures) t.mip_filter = PyramidKernel::Lanczos3;
  const OutputImage by_texture = render(s, o);
  EXPECT_EQ(by_texture.data, by_default.data);  // the same pyramids, so the same bits
  EXPECT_NE(by_texture.data, box.data);
}

// --footprint decides the footprint the texture is filtered with, not only the J AOV: with an
// anisotropic filter on the grazing plane, the three methods give three different pictures.
TEST(SceneRender, FootprintMethodReachesTheTexture) {
  SceneDescription s = load_scene_file((fs::path(test::source_dir()) / "scenes" / "checker-plane.json").string());
  RenderOptions o = tiny(s);
  o.spp = 1;
  o.filter = "ewa";
  o.aovs = {};
  std::vector<ImageValues> images;
  for (FootprintMethod m : {FootprintMethod::Differentials, FootprintMethod::Cones, FootprintMethod::ConesAniso}) {
    o.footprint = m;
    images.push_back(render(s, o).data);
  }
  EXPECT_NE(images[0], images[1]);
  EXPECT_NE(images[0], images[2]);
  EXPECT_NE(images[1], images[2]);
}

}  // namespace
}  // namespace tt
