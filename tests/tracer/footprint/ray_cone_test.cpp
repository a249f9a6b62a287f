// Ray cones: the camera cone, propagation, curvature, reflection and refraction rules, and the footprint
// each variant hands to the filters, on cases with closed forms.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "tracer/geometry/camera.h"
#include "tracer/footprint/ray_cone.h"

namespace tt {
namespace {

// A plane hit with uv = world (x, y) / L, seen along d at the origin.
SurfaceHit plane_hit(glm::dvec3 n, glm::dvec3 e1, glm::dvec3 e2, double L) {
  SurfaceHit h;
  h.ng = h.ns = n;
  h.dpdu = e1 * L;
  h.dpdv = e2 * L;
  h.uv = {0.25, 0.5};
  return h;
}

// A sphere of radius r hit at the point (0, 0, r) of its local frame with uv-independent curvature.
SurfaceHit sphere_hit(double r) {
  SurfaceHit h;
  h.ng = h.ns = {0.0, 0.0, 1.0};
  h.p = {0.0, 0.0, r};
  h.dpdu = {2.0 * r, 0.0, 0.0};  // any tangent basis: dn = dp / r on a sphere
  h.dpdv = {0.0, 3.0 * r, 0.0};
  h.dndu = h.dpdu / r;
  h.dndv = h.dpdv / r;
  return h;
}

TEST(RayCone, CameraConeMatchesTheCentrePixelDifferential) {
  CameraDesc cam;
  cam.eye = {0, 0, 0};
  cam.look_at = {0, 0, -1};
  cam.fov_deg = 60.0;
  const int W = 64, H = 48;
  Camera camera(cam, W, H);
  RayDifferential rd = camera.generate(W / 2.0, H / 2.0);
  RayCone cone = camera_ray_cone(cam, H);
  // At the centre the pixel step moves the direction by 2h/H (the ray is the axis, |D| = 1); the cone's
  // width 2 t tan(gamma / 2) = 2 t h / H equals t |dd/dy| exactly.
  for (double t : {0.5, 3.0, 100.0}) EXPECT_NEAR(cone_width_at(cone, t), t * glm::length(rd.dddy), 1e-12 * t);
  cam.type = CameraDesc::Type::Orthographic;
  cam.ortho_height = 4.8;
  EXPECT_DOUBLE_EQ(camera_ray_cone(cam, H).width, 0.1);
  EXPECT_EQ(camera_ray_cone(cam, H).spread, 0.0);
}

TEST(RayCone, FootprintOnAPlaneFacingTheRay) {
  SurfaceHit h = plane_hit({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 2.0);
  for (bool aniso : {false, true}) {
    Footprint fp = cone_footprint(h, {0, 0, -1}, 0.1, aniso);
    EXPECT_EQ(fp.uv, h.uv);
    // A disc of diameter 0.1 world units is 0.05 in uv (uv = world / 2) on both axes.
    EXPECT_NEAR(glm::length(fp.dx), 0.05, 1e-15);
    EXPECT_NEAR(glm::length(fp.dy), 0.05, 1e-15);
    EXPECT_NEAR(glm::dot(fp.dx, fp.dy), 0.0, 1e-15);
  }
}

TEST(RayCone, TiltedPlaneStretchesAlongThePlaneOfIncidence) {
  SurfaceHit h = plane_hit({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1.0);
  const double theta = 60.0 * 3.14159265358979323846 / 180.0;
  const glm::dvec3 d{std::sin(theta), 0.0, -std::cos(theta)};  // in the xz plane
  Footprint aniso = cone_footprint(h, d, 0.1, true);
  EXPECT_NEAR(glm::length(aniso.dx), 0.1 / std::cos(theta), 1e-12);  // along u: w / cos(theta) = 0.2
  EXPECT_NEAR(std::abs(aniso.dx.x), 0.2, 1e-12);
  EXPECT_NEAR(glm::length(aniso.dy), 0.1, 1e-12);  // across: w
  Footprint iso = cone_footprint(h, d, 0.1, false);
  EXPECT_NEAR(glm::length(iso.dx), 0.2, 1e-12);
  EXPECT_NEAR(glm::length(iso.dy), 0.2, 1e-12);
}

TEST(RayCone, MeanCurvatureOfASphere) {
  SurfaceHit h = sphere_hit(2.0);
  EXPECT_NEAR(mean_curvature(h, {0, 0, -1}), 0.5, 1e-12);  // seen from outside: convex
  EXPECT_NEAR(mean_curvature(h, {0, 0, 1}), -0.5, 1e-12);  // from inside: concave
  SurfaceHit flat = plane_hit({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1.0);
  EXPECT_EQ(mean_curvature(flat, {0, 0, -1}), 0.0);
}

TEST(RayCone, ReflectionAddsTwiceTheNormalTurn) {
  RayCone in{0.0, 0.01};
  RayCone flat = reflect_ray_cone(in, 10.0, 0.0);
  EXPECT_NEAR(flat.width, 2.0 * 10.0 * std::tan(0.005), 1e-15);
  EXPECT_EQ(flat.spread, 0.01);  // a flat mirror is a virtual camera: same cone
  RayCone convex = reflect_ray_cone(in, 10.0, 0.5);
  EXPECT_NEAR(convex.spread, 0.01 + 2.0 * 0.5 * flat.width, 1e-15);
  RayCone concave = reflect_ray_cone(in, 10.0, -0.5);
  EXPECT_LT(concave.spread, 0.0);  // focuses
}

TEST(RayCone, RefractionAtNormalIncidenceScalesByEta) {
  RayCone in{0.0, 0.02};
  RayCone t = refract_ray_cone(in, 5.0, 0.0, 1.0 / 1.5, 1.0, 1.0);
  EXPECT_NEAR(t.spread, 0.02 / 1.5, 1e-15);
  // A convex glass surface focuses: the curvature term (k - 1) H w is negative for eta < 1.
  RayCone lens = refract_ray_cone(in, 5.0, 0.5, 1.0 / 1.5, 1.0, 1.0);
  EXPECT_LT(lens.spread, t.spread);
  // Oblique in-plane factor: eta cos_i / cos_t.
  const double eta = 1.0 / 1.5, ci = std::cos(0.8), st = eta * std::sin(0.8), ct = std::sqrt(1 - st * st);
  EXPECT_NEAR(refract_ray_cone(in, 0.0, 0.0, eta, ci, ct).spread, 0.02 * eta * ci / ct, 1e-15);
}

TEST(RayCone, DegenerateInputFallsBackToAFiniteFootprint) {
  SurfaceHit h = plane_hit({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1.0);
  for (double w : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    Footprint fp = cone_footprint(h, {0, 0, -1}, w, true);
    EXPECT_EQ(fp.dx, glm::dvec2(1.0, 0.0));
    EXPECT_EQ(fp.dy, glm::dvec2(0.0, 1.0));
  }
  Footprint grazing = cone_footprint(h, {1, 0, 0}, 0.1, false);  // cos(theta) = 0
  EXPECT_EQ(grazing.dx, glm::dvec2(1.0, 0.0));
  SurfaceHit no_uv = h;
  no_uv.uv_valid = false;
  EXPECT_EQ(cone_footprint(no_uv, {0, 0, -1}, 0.1, true).dx, glm::dvec2(0.0, 0.0));
  FootprintMethod m;
  EXPECT_TRUE(parse_footprint_method("cones-aniso", &m));
  EXPECT_EQ(m, FootprintMethod::ConesAniso);
  EXPECT_FALSE(parse_footprint_method("cone", &m));
}

}  // namespace
}  // namespace tt
