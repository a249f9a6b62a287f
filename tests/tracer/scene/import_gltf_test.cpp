// glTF import against Debian's assimp-testmodels: BoxTextured in its three packagings, and the
// KHR_texture_transform sample with every square checked in the rendered image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "texture/core/error.h"
#include "texture/image/image.h"
#include "tracer/scene/gltf_import.h"
#include "tracer/scene/model_scene.h"
#include "tracer/render/render.h"

namespace tt {
namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2/";
const std::string kGltf = kModels + "BoxTextured-glTF/BoxTextured.gltf";
const std::string kGlb = kModels + "BoxTextured-glTF-Binary/BoxTextured.glb";
const std::string kEmbedded = kModels + "BoxTextured-glTF-Embedded/BoxTextured.gltf";
const std::string kTransform = kModels + "textureTransform/TextureTransformTest.gltf";

OutputImage tiny_render(const SceneDescription& s, int w = 64, int h = 64) {
  RenderOptions o = options_from_scene(s);
  o.width = w;
  o.height = h;
  o.spp = 1;
  o.seed = 7;
  o.aovs = {};
  return render(s, o);
}

// Largest |a - b| over the colour channels of two renders of the same size.
double max_colour_difference(const OutputImage& a, const OutputImage& b) {
  double d = 0.0;
  const int ca = a.channel("R"), cb = b.channel("R");
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int k = 0; k < 3; ++k) d = std::max(d, double(std::abs(a.pixel(x, y)[ca + k] - b.pixel(x, y)[cb + k])));
  return d;
}

TEST(ImportGltf, BoxTexturedReadsGeometryMaterialAndSampler) {
  std::vector<std::string> warnings;
  const ImportedModel m = import_gltf(kGlb, &warnings);
  ASSERT_EQ(m.shapes.size(), 1u);
  EXPECT_EQ(m.shapes[0].mesh.indices.size(), 36u);  // 6 faces, 2 triangles each
  EXPECT_EQ(m.shapes[0].mesh.uvs.size(), m.shapes[0].mesh.positions.size());
  ASSERT_EQ(m.textures.size(), 1u);
  ASSERT_TRUE(m.textures[0].texels);
  EXPECT_EQ(m.textures[0].texels->width, 211);  // CesiumLogoFlat.png is 211 x 211
  EXPECT_EQ(m.textures[0].wrap.u, Wrap::Repeat);
  EXPECT_EQ(m.default_filter, "trilinear");  // minFilter 9986 NEAREST_MIPMAP_LINEAR
  // The box is the unit cube about the origin, rotated by the root node: its bounds are those of a
  // cube of half-size 0.5 turned about x, all within sqrt(2)/2 and reaching at least 0.5.
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(m.bounds_max[k], std::sqrt(0.5) + 1e-9);
    EXPECT_GE(m.bounds_max[k], 0.5 - 1e-9);
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

// The .glb and the embedded .gltf carry the same sampler (REPEAT, REPEAT) and the same bytes, so their
// renders are the same computation: 1e-6 allows only float summation order.
TEST(ImportGltf, BinaryAndEmbeddedRenderTheSameImage) {
  const OutputImage glb = tiny_render(model_scene(kGlb));
  const OutputImage embedded = tiny_render(model_scene(kEmbedded));
  EXPECT_LE(max_colour_difference(glb, embedded), 1e-6);
}

// Debian's copy of the external-buffer .gltf changed its sampler to MIRRORED_REPEAT (s) and
// CLAMP_TO_EDGE (t). The import must keep that: the render differs from the .glb's, and the difference
// is the wrap alone, because the .glb rendered with the wrap set to (Mirror, Clamp) matches it.
TEST(ImportGltf, ExternalBufferVariantKeepsItsChangedSampler) {
  SceneDescription gltf = model_scene(kGltf);
  ASSERT_EQ(gltf.textures.size(), 1u);
  EXPECT_EQ(gltf.textures[0].wrap.u, Wrap::Mirror);
  EXPECT_EQ(gltf.textures[0].wrap.v, Wrap::Clamp);
  SceneDescription glb = model_scene(kGlb);
  const OutputImage a = tiny_render(gltf);
  const OutputImage b = tiny_render(glb);
  // Where a filter reaches over the texture's border the two wraps read different texels: the border
  // of the logo is grey on one side and blue/green on the other, so some pixel must move by > 0.01.
  EXPECT_GT(max_colour_difference(a, b), 0.01);
  glb.textures[0].wrap = {Wrap::Mirror, Wrap::Clamp};
  EXPECT_LE(max_colour_difference(a, tiny_render(glb)), 1e-6);
}

TEST(ImportGltf, ModelPlacedInSceneKeepsItsMaterialsAfterOthers) {
  SceneDescription s;
  s.materials.push_back({});
  const ImportedModel m = import_gltf(kGlb);
  append_model(s, m, glm::dmat4(2.0));
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].material, 1);
  EXPECT_EQ(s.materials[1].texture, 0);
  EXPECT_DOUBLE_EQ(s.shapes[0].transform[0][0], 2.0 * m.shapes[0].transform[0][0]);
}

TEST(ImportGltf, BrokenFilesGiveErrorsAndUnsupportedFeaturesWarnings) {
  // Truncated/invalid: the assimp test set's models with an index out of range and a missing .bin.
  EXPECT_THROW(import_gltf(kModels + "IndexOutOfRange/IndexOutOfRange.gltf"), Error);
  EXPECT_THROW(import_gltf(kModels + "MissingBin/BoxTextured.gltf"), Error);
  std::vector<std::string> warnings;
  import_gltf(kModels + "simple_skin/simple_skin.gltf", &warnings);
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(),
                          [](const std::string& w) { return w.find("skin") != std::string::npos; }));
}

// The first camera node: at its translation, looking down its -z, yfov in radians turned to degrees.
// The values are exact in double up to the one degree conversion (1e-12).
TEST(ImportGltf, FirstCameraNodeBecomesTheCamera) {
  const ImportedModel m = import_gltf(kModels + "cameras/Cameras.gltf");
  ASSERT_TRUE(m.camera);
  EXPECT_EQ(m.camera->type, CameraDesc::Type::Perspective);
  EXPECT_EQ(m.camera->eye, glm::dvec3(0.5, 0.5, 3.0));
  EXPECT_EQ(m.camera->look_at, glm::dvec3(0.5, 0.5, 2.0));
  EXPECT_NEAR(m.camera->fov_deg, 0.7 * 180.0 / 3.14159265358979323846, 1e-12);
}

// ---- KHR_texture_transform ----------------------------------------------------------------------

// Bilinear lookup with clamped edges at uv (texel centres at (i + 1/2) / size), linear RGB.
glm::dvec3 bilinear(const Image& im, glm::dvec2 uv) {
  const double x = uv.x * im.width - 0.5, y = uv.y * im.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    const Texel t = im.at(std::clamp(i, 0, im.width - 1), std::clamp(j, 0, im.height - 1));
    return glm::dvec3(t.r, t.g, t.b);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

struct Square {
  int shape;         // index into the imported shapes (nodes in file order)
  int texture;       // 0 = UV.png, 1 = Arrow.png
  double uv_extent;  // the quad's uvs run from (0, 0) at its top-left to (e, e) at its bottom-right
};

class TextureTransformImage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new SceneDescription(model_scene(kTransform));
    model_ = new ImportedModel(import_gltf(kTransform));
    // Orthographic, straight down -z, lit by ambient 1 only: each pixel is the texel colour itself.
    scene_->camera.type = CameraDesc::Type::Orthographic;
    scene_->camera.eye = {0.0, 0.0, 5.0};
    scene_->camera.look_at = {0.0, 0.0, 0.0};
    scene_->camera.up = {0.0, 1.0, 0.0};
    scene_->camera.ortho_height = 2.4;
    scene_->lights = {{LightDesc::Kind::Ambient, glm::dvec3(0.0), glm::dvec3(0.0, -1.0, 0.0), glm::dvec3(1.0)}};
    image_ = new OutputImage(tiny_render(*scene_, 240, 180));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete model_;
    delete image_;
  }

  // Mean |render - expected| over the inner 80% of the square, with expected(uv) the texture read at
  // `map(uv)` of the quad's own uv.
  template <class Map>
  double crop_error(const Square& sq, Map map) const {
    const ShapeDesc& s = model_->shapes[size_t(sq.shape)];
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const glm::dvec3& p : s.mesh.positions) {
      const glm::dvec3 w(s.transform * glm::dvec4(p, 1.0));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
    const Image& tex = *model_->textures[size_t(sq.texture)].texels;
    const double pixel = 2.4 / image_->height;  // world units per pixel
    const int r = image_->channel("R");
    double sum = 0.0;
    int n = 0;
    for (int py = 0; py < image_->height; ++py)
      for (int px = 0; px < image_->width; ++px) {
        const double wx = (px + 0.5 - 0.5 * image_->width) * pixel, wy = (0.5 * image_->height - py - 0.5) * pixel;
        const double sx = (wx - lo.x) / (hi.x - lo.x), sy = (hi.y - wy) / (hi.y - lo.y);
        if (sx < 0.1 || sx > 0.9 || sy < 0.1 || sy > 0.9) continue;
        const glm::dvec3 want = bilinear(tex, map(glm::dvec2(sx, sy) * sq.uv_extent));
        const float* got = image_->pixel(px, py) + r;
        sum += std::abs(got[0] - want.x) + std::abs(got[1] - want.y) + std::abs(got[2] - want.z);
        ++n;
      }
    EXPECT_GT(n, 1000);
    return sum / (3.0 * n);
  }

  static SceneDescription* scene_;
  static ImportedModel* model_;
  static OutputImage* image_;
};
SceneDescription* TextureTransformImage::scene_ = nullptr;
ImportedModel* TextureTransformImage::model_ = nullptr;
OutputImage* TextureTransformImage::image_ = nullptr;

// The transform as the extension defines it: uv' = offset + R(rotation) diag(scale) uv, with the
// rotation turning the image-space (v down) coordinates so that the arrow reaches the green marker.
glm::dvec2 khr(glm::dvec2 uv, glm::dvec2 offset, double rotation, glm::dvec2 scale) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  const glm::dvec2 q = uv * scale;
  return offset + glm::dvec2(c * q.x + s * q.y, -s * q.x + c * q.y);
}

// Tolerances: a correct square differs from its expected crop only where the renderer's jittered
// sample (1 spp) lands elsewhere than the pixel centre, which matters across the texture's sharp edges
// (arrow, check mark, borders): measured 0.012-0.032 mean. A wrong transform shows another part of the
// picture: measured 0.20-0.59. The limits sit between with room on both sides.
constexpr double kMatch = 0.05, kMismatch = 0.1;

TEST_F(TextureTransformImage, OffsetSquaresShowTheirLabelledQuadrant) {
  const glm::dvec2 offsets[3] = {{0.5, 0.0}, {0.0, 0.5}, {0.5, 0.5}};
  for (int i = 0; i < 3; ++i) {
    const Square sq{i, 0, 0.5};
    EXPECT_LT(crop_error(sq, [&](glm::dvec2 uv) { return uv + offsets[i]; }), kMatch) << "square " << i;
    // Without the offset the square would show the top-left quadrant (the sample's "not supported").
    EXPECT_GT(crop_error(sq, [&](glm::dvec2 uv) { return uv; }), kMismatch) << "square " << i;
  }
}

TEST_F(TextureTransformImage, RotationScaleAndAllShowTheTransformedArrow) {
  // Shapes in node order: 3 Rotation, 4..6 its markers, 7 Scale, 8..9 its markers, 10 All.
  const double rot = 0.39269908169872414;
  const Square rotation{3, 1, 1.0}, scale{7, 1, 1.0}, all{10, 1, 1.0};
  EXPECT_LT(crop_error(rotation, [&](glm::dvec2 uv) { return khr(uv, {0, 0}, rot, {1, 1}); }), kMatch);
  EXPECT_GT(crop_error(rotation, [&](glm::dvec2 uv) { return khr(uv, {0, 0}, -rot, {1, 1}); }), kMismatch);
  EXPECT_LT(crop_error(scale, [&](glm::dvec2 uv) { return khr(uv, {0, 0}, 0.0, {1.5, 1.5}); }), kMatch);
  EXPECT_GT(crop_error(scale, [&](glm::dvec2 uv) { return uv; }), kMismatch);
  EXPECT_LT(crop_error(all, [&](glm::dvec2 uv) { return khr(uv, {-0.2, -0.1}, 0.3, {1.5, 1.5}); }), kMatch);
  EXPECT_GT(crop_error(all, [&](glm::dvec2 uv) { return khr(uv, {-0.2, -0.1}, -0.3, {1.5, 1.5}); }), kMismatch);
}

}  // namespace
}  // namespace tt
