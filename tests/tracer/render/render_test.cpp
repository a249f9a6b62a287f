// The film: determinism across thread counts, finite AOVs everywhere, and what the AOVs hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "tracer/output/image_output.h"

#include "tests/tracer/scene_builders.h"
#include "texture/core/error.h"
#include "tracer/render/render.h"

namespace tt {
namespace {

// A scene with every shape and material, a textured floor seen to the horizon (grazing differentials),
// sky (misses), a mirror and a glass sphere, a glass tube and all three light kinds.
SceneDescription busy_scene() {
  SceneDescription s;
  s.file = "busy (test)";
  s.camera = test::pinhole({0.0, 0.6, 5.0}, {0.0, 0.5, 0.0}, 60.0);
  s.film.max_depth = 6;
  s.film.background = {0.3, 0.4, 0.6};
  TextureDesc grid;
  grid.kind = TextureDesc::Kind::GeneratedUvGrid;
  grid.name = "grid";
  grid.resolution = 64;
  s.textures.push_back(grid);
  TextureDesc checks;
  checks.kind = TextureDesc::Kind::Checker;
  checks.name = "checks";
  s.textures.push_back(checks);
  int floor = test::add_material(s, MaterialDesc::Kind::Diffuse);
  s.materials[floor].texture = 0;
  int wall = test::add_material(s, MaterialDesc::Kind::Diffuse);
  s.materials[wall].texture = 1;
  int mirror = test::add_material(s, MaterialDesc::Kind::Mirror);
  int glass = test::add_material(s, MaterialDesc::Kind::Glass);
  test::add_quad(s, floor, glm::dmat4(1.0), {200, 200}, {50, 50});
  test::add_quad(s, wall, test::facing_plus_z({0, 1, -4}), {6, 3}, {3, 2});
  test::add_sphere(s, mirror, {-1.2, 0.7, 0}, 0.7);
  test::add_sphere(s, glass, {1.0, 0.5, 1.0}, 0.5);
  test::add_cylinder(s, glass, 0.3, 0.0, 1.5, glm::translate(glm::dmat4(1.0), {0.0, 0.0, -1.0}));
  LightDesc sun;
  sun.kind = LightDesc::Kind::Directional;
  sun.direction = {-0.3, -1.0, -0.4};
  sun.intensity = glm::dvec3(2.0);
  LightDesc lamp;
  lamp.kind = LightDesc::Kind::Point;
  lamp.position = {0.0, 3.0, 2.0};
  lamp.intensity = glm::dvec3(5.0);
  LightDesc sky;
  sky.kind = LightDesc::Kind::Ambient;
  sky.intensity = glm::dvec3(0.2);
  s.lights = {sun, lamp, sky};
  return s;
}

RenderOptions small(const SceneDescription& s, int w, int h, int spp) {
  RenderOptions o = options_from_scene(s);
  o.width = w;
  o.height = h;
  o.spp = spp;
  return o;
}

// Same bits: compared with memcmp, not a tolerance, because the design promises identical output.
TEST(Render, SameBitsOnOneAndTwoThreads) {
  SceneDescription s = busy_scene();
  RenderOptions o = small(s, 48, 32, 4);
  o.threads = 1;
  OutputImage a = render(s, o);
  o.threads = 2;
  OutputImage b = render(s, o);
  ASSERT_EQ(a.data.size(), b.data.size());
  EXPECT_EQ(std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)), 0);
  // And the image is not trivially constant (a render that drew nothing would also match).
  float lo = a.data[0], hi = a.data[0];
  for (int i = 0; i < a.width * a.height; ++i) {
    lo = std::min(lo, a.data[i * a.channels.size()]);
    hi = std::max(hi, a.data[i * a.channels.size()]);
  }
  EXPECT_GT(hi - lo, 0.1f);
}

void expect_all_finite(const OutputImage& img, const std::string& what) {
  long bad = 0;
  for (float v : img.data) bad += !std::isfinite(v);
  EXPECT_EQ(bad, 0) << what;
}

// Every AOV of every scene finite, with every filter, including grazing floors, misses and a thin lens.
TEST(Render, NoNonFiniteValueInAnyChannel) {
  SceneDescription s = busy_scene();
  for (const std::string filter : {"point", "trilinear"}) {
    RenderOptions o = small(s, 32, 32, 2);
    o.filter = filter;
    RenderStats stats;
    expect_all_finite(render(s, o, &stats), filter);
    EXPECT_EQ(stats.nonfinite, 0) << filter;
    EXPECT_GT(stats.rays, uint64_t(32 * 32 * 2));
  }
  // Looking along the floor from just above it: every hit is grazing.
  s.camera = test::pinhole({0.0, 1e-4, 5.0}, {0.0, 1e-4, 0.0}, 30.0);
  expect_all_finite(render(s, small(s, 32, 16, 1)), "grazing");
  s.camera.aperture = 0.05;
  expect_all_finite(render(s, small(s, 32, 16, 4)), "thin lens");
  s.camera = CameraDesc{};
  s.camera.type = CameraDesc::Type::Orthographic;
  s.camera.eye = {0, 0.01, 5};
  s.camera.look_at = {0, 0, 0};
  expect_all_finite(render(s, small(s, 32, 16, 1)), "orthographic");
}

// The render leaves its image's values unwritten until the tiles write them (make_unwritten_output_image),
// so every value must be written: partial tiles and blocks (45 x 30, a crop from odd corners), colour
// alone (the packet path's store_colour) and with AOVs, packets on and off. An image of the same size
// full of a sentinel is freed just before each frame (after the scene and textures are built): glibc's
// allocator hands that block back for the same size, so a value no tile writes shows up as the sentinel.
// (A finite one: the film turns non-finite values into 0 after writing them, which would hide a NaN.)
// Under AddressSanitizer freed blocks are quarantined and the test cannot fail; valgrind's memcheck on
// `tracer render` is the check that does not depend on the allocator.
TEST(Render, WritesEveryValueOfItsImage) {
  SceneDescription s = busy_scene();
  for (const bool packets : {true, false}) {
    for (const bool aovs : {false, true}) {
      for (const bool crop : {false, true}) {
        RenderOptions o = small(s, 45, 30, 1);
        o.packets = packets;
        if (!aovs) o.aovs = {};
        if (crop) o.crop = PixelWindow{3, 5, 37, 29};
        const int w = crop ? 34 : 45, h = crop ? 24 : 30;
        const std::string what =
            std::string(packets ? "packets" : "one ray") + (aovs ? ", AOVs" : ", colour") + (crop ? ", crop" : "");
        constexpr float kSentinel = -7.25e29f;
        const Renderer renderer(s, o);
        { OutputImage poison = make_output_image(w, h, render_channels(o), kSentinel); }
        const OutputImage img = renderer.run();
        ASSERT_EQ(img.data.size(), size_t(w) * size_t(h) * render_channels(o).size()) << what;
        EXPECT_EQ(std::count(img.data.begin(), img.data.end(), kSentinel), 0) << what;
        expect_all_finite(img, what);
      }
    }
  }
}

// The AOVs of a textured plane facing the camera: depth is the distance along the ray (the plane at
// z = 0 seen from z = D: t = D / cos, which is D at the centre pixel), the normal is +z, and J at spp = 4
// is still the per-pixel Jacobian (2 D a h s_u / (W sx), see uv_jacobian_test.cpp), to float precision.
TEST(Render, AovsOfAPlaneFacingTheCamera) {
  SceneDescription s;
  s.camera = test::pinhole({0, 0, 3}, {0, 0, 0}, 40.0);
  int m = test::add_material(s, MaterialDesc::Kind::Diffuse);
  test::add_quad(s, m, test::facing_plus_z({0, 0, 0}), {10, 10});
  LightDesc amb;
  amb.kind = LightDesc::Kind::Ambient;
  s.lights = {amb};
  RenderOptions o = small(s, 33, 33, 4);
  OutputImage img = render(s, o);
  const float* c = img.pixel(16, 16);
  double h = std::tan(glm::radians(20.0)), dudx = 2 * 3 * h / (33 * 10.0);
  // The centre pixel's samples are within half a pixel of the axis: depth D / cos <= D (1 + (h/33)^2).
  EXPECT_NEAR(c[img.channel("depth")], 3.0, 3.0 * 1e-4);
  EXPECT_NEAR(c[img.channel("N.z")], 1.0, 1e-6);
  EXPECT_NEAR(c[img.channel("J.dudx")], dudx, 1e-6 * dudx);
  EXPECT_NEAR(c[img.channel("J.dvdy")], dudx, 1e-6 * dudx);  // square pixels, square quad
  EXPECT_NEAR(c[img.channel("uv.u")], 0.5, 0.5 * dudx);
  // Radiance of a white (0.8) Lambertian surface under unit ambient light is its albedo.
  EXPECT_NEAR(c[0], 0.8, 1e-6);
  // A corner pixel beyond the quad? No: the quad covers the view, so every pixel has depth > 0.
  EXPECT_GT(img.pixel(0, 0)[img.channel("depth")], 3.0f);
}

// lod is log2 of the width in texels of the footprint the filter received: on the facing plane that is
// |du/dx| * resolution * (spp scale), constant over the film, so every sample agrees and the pixel mean
// is exact to float rounding. At spp = 16 the scale is 1/4, two levels finer than at spp = 1. The uv
// transform's scale 2 doubles the width (one more level). aniso is 1: square pixels on a square quad.
TEST(Render, LodAovIsTheFootprintWidthInTexels) {
  SceneDescription s;
  s.camera = test::pinhole({0, 0, 3}, {0, 0, 0}, 40.0);
  TextureDesc t;
  t.kind = TextureDesc::Kind::GeneratedChecker;
  t.name = "checks";
  t.resolution = 256;
  t.uv.scale = glm::dvec2(2.0);
  s.textures.push_back(t);
  int m = test::add_material(s, MaterialDesc::Kind::Diffuse);
  s.materials[m].texture = 0;
  test::add_quad(s, m, test::facing_plus_z({0, 0, 0}), {10, 10});
  const double dudx = 2 * 3 * std::tan(glm::radians(20.0)) / (32 * 10.0);
  for (int spp : {1, 16}) {
    OutputImage img = render(s, small(s, 32, 32, spp));
    const float* c = img.pixel(9, 20);
    double expected = std::log2(dudx * 2.0 * 256 / std::sqrt(double(spp)));
    EXPECT_NEAR(c[img.channel("lod")], expected, 1e-5) << spp << " spp";
    EXPECT_NEAR(c[img.channel("aniso")], 1.0, 1e-5) << spp << " spp";
  }
}

// Misses give background radiance and zero AOVs.
TEST(Render, MissesShowTheBackgroundAndZeroAovs) {
  SceneDescription s;
  s.film.background = {0.25, 0.5, 0.75};
  s.materials.push_back(MaterialDesc{});
  RenderOptions o = small(s, 8, 8, 1);
  OutputImage img = render(s, o);
  const float* p = img.pixel(3, 5);
  EXPECT_FLOAT_EQ(p[0], 0.25f);
  EXPECT_FLOAT_EQ(p[2], 0.75f);
  for (size_t c = 3; c < img.channels.size(); ++c) EXPECT_EQ(p[c], 0.0f) << img.channels[c];
}

TEST(Render, UnknownAovIsAnError) {
  SceneDescription s = busy_scene();
  RenderOptions o = small(s, 8, 8, 1);
  o.aovs = {"uv", "normals"};
  try {
    render(s, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("normals"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tt
