// Scene textures: the uv transform on a footprint, and realising image and generated textures.
#include <gtest/gtest.h>

#include <fstream>

#include "texture/core/error.h"
#include "tests/support/test_paths.h"
#include "tracer/scene/scene_file.h"
#include "tracer/scene/scene_textures.h"

namespace tt {
namespace {

TEST(UvTransform, ScalesRotatesThenOffsets) {
  UvTransform t;
  t.scale = {2.0, 3.0};
  t.rotation_deg = 90.0;
  t.offset = {0.25, 0.5};
  // R(90) (1, 0) = (0, 1), scaled (0, 3), moved (0.25, 3.5). J columns go through A alone.
  const Footprint out = apply_uv_transform(t, {{1.0, 0.0}, {0.1, 0.0}, {0.0, 0.2}});
  // cos(pi / 2) in double is 6e-17, so the zero entries are zero to 1e-15.
  EXPECT_NEAR(out.uv.x, 0.25, 1e-15);
  EXPECT_NEAR(out.uv.y, 3.5, 1e-15);
  EXPECT_NEAR(out.dx.x, 0.0, 1e-15);
  EXPECT_NEAR(out.dx.y, 0.3, 1e-15);   // (0.1, 0) -> (0, 0.1) -> (0, 0.3)
  EXPECT_NEAR(out.dy.x, -0.4, 1e-15);  // (0, 0.2) -> (-0.2, 0) -> (-0.4, 0)
  EXPECT_NEAR(out.dy.y, 0.0, 1e-15);
}

TEST(UvTransform, IdentityLeavesTheFootprintAlone) {
  const Footprint in{{0.3, -0.7}, {1e-3, 2e-3}, {-4e-3, 5e-3}};
  const Footprint out = apply_uv_transform(UvTransform{}, in);
  EXPECT_EQ(out.uv, in.uv);
  EXPECT_EQ(out.dx, in.dx);
  EXPECT_EQ(out.dy, in.dy);
}

TEST(SceneTextures, ImageFileIsFoundBesideTheSceneAndDecoded) {
  // A 2x1 8-bit PPM beside a scene that names it relatively: auto colour space decodes it as sRGB.
  const std::string dir = test::scratch_dir() + "/scene-textures";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/two.ppm") << "P3\n2 1\n255\n255 0 0  0 0 255\n";
  std::ofstream(dir + "/scene.json") << R"({
    "camera": {"type": "orthographic", "eye": [0, 0, 1], "look_at": [0, 0, 0], "height": 1},
    "textures": [{"name": "two", "type": "image", "file": "two.ppm", "wrap": ["clamp", "mirror"]}],
    "materials": [{"name": "m", "type": "diffuse", "texture": "two"}],
    "shapes": [{"type": "quad", "material": "m"}]})";
  const SceneDescription s = load_scene_file(dir + "/scene.json");
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(std::filesystem::path(s.textures[0].file), std::filesystem::absolute(dir + "/two.ppm").lexically_normal());
  EXPECT_EQ(s.textures[0].wrap.u, Wrap::Clamp);
  EXPECT_EQ(s.textures[0].wrap.v, Wrap::Mirror);
  const TexturePtr tex = realize_texture(s.textures[0]);
  ASSERT_EQ(tex->width(), 2);
  EXPECT_EQ(tex->base().at(0, 0), Texel(1, 0, 0, 1));  // sRGB 255 and 0 decode to exactly 1 and 0
  EXPECT_EQ(tex->base().at(1, 0), Texel(0, 0, 1, 1));
}

TEST(SceneTextures, GeneratedKindsBecomeTexturesAndCheckerDoesNot) {
  TextureDesc d;
  d.kind = TextureDesc::Kind::GeneratedUvGrid;
  d.resolution = 16;
  d.checks = 4;
  TexturePtr t = realize_texture(d);
  EXPECT_EQ(t->width(), 16);
  EXPECT_EQ(t->base().at(0, 0), Texel(1.0f));  // a grid line
  d.kind = TextureDesc::Kind::GeneratedZonePlate;
  EXPECT_EQ(realize_texture(d)->height(), 16);
  d.kind = TextureDesc::Kind::Checker;
  d.name = "procedural";
  EXPECT_THROW(realize_texture(d), Error);
  EXPECT_EQ(checkerboard_of(d).checks(), 4);
}

}  // namespace
}  // namespace tt
