// The uv Jacobian of a plane facing a pinhole camera against its closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/tracer/scene_builders.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"

namespace tt {
namespace {

// A quad of size (sx, sz) turned to face +z at distance D from a pinhole at the origin looking down -z.
// A parallel plane is mapped affinely onto the film: world X = D (2x/W - 1) a h, Y = D (1 - 2y/H) h with
// h = tan(fov / 2), a = W / H. The quad's uv is u = s_u (X / sx + 1/2), v = s_v (-Y / sz + 1/2) (its local
// z is world -y), so at every pixel
//     du/dx = 2 D a h s_u / (W sx),  dv/dy = 2 D h s_v / (H sz),  du/dy = dv/dx = 0.
// Everything is computed in double on an exact plane: the only error is rounding, ~1e-15 relative; 1e-10
// leaves room for the few dozen operations on the way.
TEST(UvJacobian, PlaneFacingTheCameraIsTheClosedForm) {
  const int W = 48, H = 32;
  const double D = 3.0, fov = 50.0, sx = 4.0, sz = 3.0;
  const glm::dvec2 s_uv{2.0, 5.0};
  SceneDescription s;
  s.camera = test::pinhole({0, 0, D}, {0, 0, 0}, fov);
  int m = test::add_material(s, MaterialDesc::Kind::Diffuse);
  test::add_quad(s, m, test::facing_plus_z({0, 0, 0}), {sx, sz}, s_uv);
  EmbreeScene scene(s);
  Camera cam(s.camera, W, H);
  const double h = std::tan(glm::radians(fov / 2)), a = double(W) / H;
  const double dudx = 2 * D * a * h * s_uv.x / (W * sx), dvdy = 2 * D * h * s_uv.y / (H * sz);
  for (glm::dvec2 px : {glm::dvec2(24, 16), glm::dvec2(3.5, 2.5), glm::dvec2(44.2, 30.1)}) {
    RayDifferential r = cam.generate(px.x, px.y);
    auto hit = scene.intersect(r.ray);
    ASSERT_TRUE(hit);
    HitDifferentials diff = compute_differentials(r, *hit);
    ASSERT_TRUE(diff.valid);
    Footprint fp = hit_footprint(*hit, diff);
    EXPECT_NEAR(fp.dx.x, dudx, 1e-10 * dudx);
    EXPECT_NEAR(fp.dy.y, dvdy, 1e-10 * dvdy);
    EXPECT_NEAR(fp.dx.y, 0.0, 1e-10 * dvdy);
    EXPECT_NEAR(fp.dy.x, 0.0, 1e-10 * dudx);
    // The uv itself, from the same affine map.
    double X = D * (2 * px.x / W - 1) * a * h, Y = D * (1 - 2 * px.y / H) * h;
    EXPECT_NEAR(fp.uv.x, s_uv.x * (X / sx + 0.5), 1e-12);
    EXPECT_NEAR(fp.uv.y, s_uv.y * (-Y / sz + 0.5), 1e-12);
  }
}

// On a sphere seen head-on, the analytic frame gives |du/dx| at the point nearest the camera from the
// sphere's geometry: a pixel step moves the hit by (D - r) * 2 a h / W along x on the tangent plane
// (the tangent plane is parallel to the film there), and u = phi / 2 pi changes by that over 2 pi r.
TEST(UvJacobian, SphereFacingTheCameraAtItsNearestPoint) {
  const int W = 64, H = 64;
  const double D = 5.0, r = 1.0, fov = 30.0;
  SceneDescription s;
  s.camera = test::pinhole({0, 0, D}, {0, 0, 0}, fov);
  int m = test::add_material(s, MaterialDesc::Kind::Diffuse);
  test::add_sphere(s, m, {0, 0, 0}, r);
  EmbreeScene scene(s);
  Camera cam(s.camera, W, H);
  RayDifferential ray = cam.generate(W / 2.0, H / 2.0);
  auto hit = scene.intersect(ray.ray);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, D - r, 1e-12);
  HitDifferentials diff = compute_differentials(ray, *hit);
  ASSERT_TRUE(diff.valid);
  double step = (D - r) * 2 * std::tan(glm::radians(fov / 2)) / W;
  EXPECT_NEAR(diff.duvdx.x, step / (2 * M_PI * r), 1e-12);
  EXPECT_NEAR(diff.duvdy.y, step / (M_PI * r), 1e-12);  // v = theta / pi grows downwards like y
  EXPECT_NEAR(hit->uv.x, 0.75, 1e-12);                  // phi = atan2(-z, x) = 3 pi / 2 at +z
  EXPECT_NEAR(hit->uv.y, 0.5, 1e-12);
}

}  // namespace
}  // namespace tt
