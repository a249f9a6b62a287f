// Camera differentials against central differences of the rays of neighbouring film positions.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "tracer/geometry/camera.h"

namespace tt {
namespace {

// Central difference with step eps (pixels): error eps^2 / 6 * |f'''|. The rays' directions change on the
// scale of the whole film (W = 64 px), so |f'''| / |f'| ~ (1 / 64)^2 and the relative truncation error at
// eps = 1e-3 is ~ 1e-6 / 6 / 4096 ~ 4e-11; rounding contributes ~ 1e-16 / eps = 1e-13 per unit length.
// A tolerance of 1e-8 relative (plus 1e-12 absolute) holds both with a wide margin; a wrong factor in the
// formula (a 2, an aspect ratio, a missing normalisation) is off by 1e-2 or far more.
constexpr double kEps = 1e-3;

void expect_near_vec(const glm::dvec3& a, const glm::dvec3& b, const char* what) {
  double tol = 1e-8 * std::max(glm::length(a), glm::length(b)) + 1e-12;
  EXPECT_LE(glm::length(a - b), tol) << what << ": analytic (" << a.x << ", " << a.y << ", " << a.z
                                     << ") vs finite difference (" << b.x << ", " << b.y << ", " << b.z << ")";
}

void check_camera(const CameraDesc& desc, int w, int h, double lx, double ly) {
  Camera cam(desc, w, h);
  for (glm::dvec2 px : {glm::dvec2(3.25, 7.5), glm::dvec2(32.0, 24.0), glm::dvec2(60.7, 1.3)}) {
    RayDifferential r = cam.generate(px.x, px.y, lx, ly);
    ASSERT_TRUE(r.has_differentials);
    EXPECT_NEAR(glm::length(r.ray.d), 1.0, 1e-15);
    auto xp = cam.generate(px.x + kEps, px.y, lx, ly), xm = cam.generate(px.x - kEps, px.y, lx, ly);
    auto yp = cam.generate(px.x, px.y + kEps, lx, ly), ym = cam.generate(px.x, px.y - kEps, lx, ly);
    expect_near_vec(r.dodx, (xp.ray.o - xm.ray.o) / (2 * kEps), "do/dx");
    expect_near_vec(r.dody, (yp.ray.o - ym.ray.o) / (2 * kEps), "do/dy");
    expect_near_vec(r.dddx, (xp.ray.d - xm.ray.d) / (2 * kEps), "dd/dx");
    expect_near_vec(r.dddy, (yp.ray.d - ym.ray.d) / (2 * kEps), "dd/dy");
  }
}

TEST(CameraDifferentials, PinholeMatchesFiniteDifferences) {
  CameraDesc c;
  c.eye = {0.3, 1.0, 5.0};
  c.look_at = {0.0, 0.2, 0.0};
  c.fov_deg = 50.0;
  check_camera(c, 64, 48, 0.5, 0.5);
}

TEST(CameraDifferentials, ThinLensMatchesFiniteDifferencesForAFixedLensSample) {
  CameraDesc c;
  c.eye = {0.0, 2.0, 4.0};
  c.look_at = {0.0, 0.0, 0.0};
  c.fov_deg = 35.0;
  c.aperture = 0.2;
  c.focus_distance = 3.0;
  check_camera(c, 64, 64, 0.83, 0.21);
}

TEST(CameraDifferentials, OrthographicMatchesFiniteDifferences) {
  CameraDesc c;
  c.type = CameraDesc::Type::Orthographic;
  c.eye = {1.0, 3.0, 2.0};
  c.look_at = {0.0, 0.0, 0.0};
  c.ortho_height = 3.0;
  check_camera(c, 64, 32, 0.5, 0.5);
}

// The rays of neighbouring pixels differ by exactly one pixel step: the film is 2 a h wide at unit
// distance (pinhole), so |dD/dx| = 2 a h / W before normalisation, and at the centre of the film
// D = w has unit length, where |dd/dx| = 2 a h / W exactly.
TEST(CameraDifferentials, PinholeStepAtTheCentreIsTheClosedForm) {
  CameraDesc c;
  c.eye = {0.0, 0.0, 3.0};
  c.look_at = {0.0, 0.0, 0.0};
  c.fov_deg = 60.0;
  Camera cam(c, 40, 20);
  RayDifferential r = cam.generate(20.0, 10.0);
  double h = std::tan(glm::radians(30.0));
  EXPECT_NEAR(glm::length(r.dddx), 2.0 * 2.0 * h / 40.0, 1e-15);
  EXPECT_NEAR(glm::length(r.dddy), 2.0 * h / 20.0, 1e-15);
}

TEST(CameraDifferentials, SppScaleIsOneOverRootSppWithAFloorOfOneEighth) {
  EXPECT_DOUBLE_EQ(spp_footprint_scale(1), 1.0);
  EXPECT_DOUBLE_EQ(spp_footprint_scale(4), 0.5);
  EXPECT_DOUBLE_EQ(spp_footprint_scale(16), 0.25);
  EXPECT_DOUBLE_EQ(spp_footprint_scale(256), 0.125);
}

}  // namespace
}  // namespace tt
