// OBJ + MTL import: Debian's assimp-testmodels spider (backslash texture paths) and the MTL texture
// options that map onto ours.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/support/test_paths.h"
#include "texture/core/error.h"
#include "tracer/scene/model_scene.h"
#include "tracer/scene/obj_geometry.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_textures.h"

namespace tt {
namespace {

const std::string kSpider = "/usr/share/assimp/models/OBJ/spider.obj";

TEST(ImportObj, SpiderFindsEveryTextureDespiteBackslashes) {
  std::vector<std::string> warnings;
  const ImportedModel m = load_obj_model(kSpider, &warnings);
  // spider.mtl defines 5 materials, each with a map_Kd written as ".\name.jpg"; the OBJ uses 4 of them
  // (Brusttex is never named by usemtl), and only used materials are imported.
  EXPECT_EQ(m.textures.size(), 4u);
  EXPECT_EQ(m.materials.size(), m.shapes.size());
  for (const TextureDesc& t : m.textures) {
    EXPECT_TRUE(std::filesystem::is_regular_file(t.file)) << t.file;
    EXPECT_EQ(t.file.find('\\'), std::string::npos) << t.file;
    EXPECT_GT(realize_texture(t)->width(), 0) << t.file;
  }
  size_t triangles = 0;
  for (const ShapeDesc& s : m.shapes) {
    triangles += s.mesh.indices.size() / 3;
    EXPECT_EQ(s.mesh.uvs.size(), s.mesh.positions.size());
  }
  EXPECT_GT(triangles, 100u);
}

TEST(ImportObj, SpiderRendersTexturedAndFinite) {
  SceneDescription s = model_scene(kSpider);
  RenderOptions o = options_from_scene(s);
  o.width = o.height = 32;
  o.spp = 1;
  o.aovs = {};
  RenderStats stats;
  const OutputImage img = render(s, o, &stats);
  EXPECT_EQ(stats.nonfinite, 0);
  double sum = 0.0;
  for (float v : img.data) sum += v;
  EXPECT_GT(sum, 1.0);  // something lit is in view (the automatic camera frames the bounds)
}

// -s and -o act on OBJ's v-up texture coordinates, t = s v + o; ours is v' = 1 - v, so our transform
// is scale s and offset (o_u, 1 - s_v - o_v). Exact in binary for these values.
TEST(ImportObj, MtlTextureOptionsMapToTheUvTransformAndWrap) {
  const std::string dir = test::scratch_dir();
  std::ofstream(dir + "/opt.mtl") << "newmtl m\nKd 0.5 0.5 0.5\nmap_Kd -s 2 3 1 -o 0.25 0.5 0 -clamp on "
                                     "/usr/share/assimp/models/OBJ/SpiderTex.jpg\n";
  std::ofstream(dir + "/opt.obj")
      << "mtllib opt.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
  const ImportedModel m = load_obj_model(dir + "/opt.obj");
  ASSERT_EQ(m.textures.size(), 1u);
  const TextureDesc& t = m.textures[0];
  EXPECT_EQ(t.uv.scale, glm::dvec2(2.0, 3.0));
  EXPECT_EQ(t.uv.offset, glm::dvec2(0.25, -2.5));
  EXPECT_EQ(t.wrap.u, Wrap::Clamp);
  EXPECT_EQ(t.wrap.v, Wrap::Clamp);
  EXPECT_EQ(t.color, ColorSpaceChoice::SRGB);

  std::ofstream(dir + "/missing.mtl") << "newmtl m\nmap_Kd no_such.png\n";
  std::ofstream(dir + "/missing.obj") << "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
  try {
    load_obj_model(dir + "/missing.obj");
    ADD_FAILURE() << "a missing map_Kd must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tt
