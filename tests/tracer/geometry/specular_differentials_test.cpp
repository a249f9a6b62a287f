// Reflected and refracted ray differentials against central differences of real neighbouring rays traced
// through the scene (Embree hits refined in double), after one and two specular bounces.
#include <gtest/gtest.h>

#include <vector>

#include <glm/geometric.hpp>

#include "tests/tracer/scene_builders.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/geometry/specular.h"

namespace tt {
namespace {

// Follows the specular path from film point (x, y): mirrors reflect, glass refracts (reflects under total
// internal reflection). Returns the ray after each bounce, the camera ray first; stops at a miss.
std::vector<RayDifferential> trace_chain(const SceneDescription& desc, const EmbreeScene& scene, const Camera& cam,
                                         double x, double y, int bounces) {
  std::vector<RayDifferential> rays{cam.generate(x, y)};
  for (int b = 0; b < bounces; ++b) {
    const RayDifferential& in = rays.back();
    auto hit = scene.intersect(in.ray);
    if (!hit) break;
    HitDifferentials diff = compute_differentials(in, *hit);
    const MaterialDesc& m = desc.materials[hit->material];
    if (m.kind == MaterialDesc::Kind::Glass) {
      bool entering = glm::dot(in.ray.d, hit->ng) < 0.0;
      double eta = entering ? 1.0 / m.ior : m.ior;
      auto t = refract_ray(in, *hit, diff, eta, scene.epsilon());
      rays.push_back(t ? *t : reflect_ray(in, *hit, diff, scene.epsilon()));
    } else {
      rays.push_back(reflect_ray(in, *hit, diff, scene.epsilon()));
    }
  }
  return rays;
}

// Central differences with eps = 1e-3 pixel. Truncation is eps^2 / 6 |f'''|: the paths change on the
// scale of the 64-pixel film and of the curvature radius of the spheres (tens of pixels on screen), so the
// relative truncation error is below ~ 1e-6 / 6 * (1/10)^2 ~ 2e-9; hit points are exact to ~1e-15 of the
// scene size (double refinement), which the difference divides by 2 eps: ~ 1e-12. The tolerance, 1e-6
// relative, is far above both and far below what a wrong formula gives (the eta vs 1/eta slip, a missing
// dn/dx term or a sign error are off by 10% or more). The test also checks the truncation estimate by
// Richardson's rule, |D(2 eps) - D(eps)| / 3, stays well below the tolerance, so the tolerance is not
// hiding a finite-difference problem.
constexpr double kEps = 1e-3;
constexpr double kRel = 1e-6;

struct Check {
  glm::dvec3 analytic, fd, fd2;
};

void expect_match(const Check& c, const std::string& what) {
  double scale = std::max(glm::length(c.analytic), glm::length(c.fd));
  double tol = kRel * scale + 1e-12;
  EXPECT_LE(glm::length(c.analytic - c.fd), tol)
      << what << ": analytic (" << c.analytic.x << ", " << c.analytic.y << ", " << c.analytic.z
      << ") vs finite difference (" << c.fd.x << ", " << c.fd.y << ", " << c.fd.z << ")";
  EXPECT_LE(glm::length(c.fd2 - c.fd) / 3.0, 0.1 * tol) << what << ": finite differences not converged";
}

// Checks every differential of every ray along the path through (x, y).
void check_path(const SceneDescription& desc, glm::dvec2 px, int bounces) {
  EmbreeScene scene(desc);
  Camera cam(desc.camera, desc.film.width, desc.film.height);
  auto base = trace_chain(desc, scene, cam, px.x, px.y, bounces);
  ASSERT_EQ(int(base.size()), bounces + 1) << "the path must bounce " << bounces << " times";
  auto at = [&](double dx, double dy) { return trace_chain(desc, scene, cam, px.x + dx, px.y + dy, bounces); };
  auto xp = at(kEps, 0), xm = at(-kEps, 0), yp = at(0, kEps), ym = at(0, -kEps);
  auto xp2 = at(2 * kEps, 0), xm2 = at(-2 * kEps, 0), yp2 = at(0, 2 * kEps), ym2 = at(0, -2 * kEps);
  for (int k = 1; k <= bounces; ++k) {
    ASSERT_TRUE(base[k].has_differentials) << "bounce " << k;
    ASSERT_EQ(xp.size(), base.size());
    ASSERT_EQ(ym2.size(), base.size());
    auto fd = [&](auto get, auto& p, auto& m, double e) { return (get(p[k]) - get(m[k])) / (2 * e); };
    auto o = [](const RayDifferential& r) { return r.ray.o; };
    auto d = [](const RayDifferential& r) { return r.ray.d; };
    std::string b = "bounce " + std::to_string(k) + " ";
    expect_match({base[k].dodx, fd(o, xp, xm, kEps), fd(o, xp2, xm2, 2 * kEps)}, b + "do/dx");
    expect_match({base[k].dody, fd(o, yp, ym, kEps), fd(o, yp2, ym2, 2 * kEps)}, b + "do/dy");
    expect_match({base[k].dddx, fd(d, xp, xm, kEps), fd(d, xp2, xm2, 2 * kEps)}, b + "dd/dx");
    expect_match({base[k].dddy, fd(d, yp, ym, kEps), fd(d, yp2, ym2, 2 * kEps)}, b + "dd/dy");
  }
}

SceneDescription base_scene() {
  SceneDescription s;
  s.film.width = 64;
  s.film.height = 64;
  s.camera = test::pinhole({0.0, 1.0, 6.0}, {0.0, 0.5, 0.0}, 40.0);
  return s;
}

TEST(SpecularDifferentials, PlaneMirrorOneAndTwoBounces) {
  SceneDescription s = base_scene();
  int mirror = test::add_material(s, MaterialDesc::Kind::Mirror);
  // A tilted mirror in front of the camera and a second one above, facing down, to bounce once more.
  test::add_quad(s, mirror, glm::rotate(glm::dmat4(1.0), glm::radians(20.0), glm::dvec3(1, 0.3, 0)), {8, 8});
  test::add_quad(s, mirror,
                 glm::rotate(glm::translate(glm::dmat4(1.0), {0, 4, 0}), glm::radians(180.0), glm::dvec3(1, 0, 0.2)),
                 {40, 40});
  check_path(s, {30.3, 45.6}, 1);
  check_path(s, {30.3, 45.6}, 2);
}

TEST(SpecularDifferentials, SphereMirrorOneAndTwoBounces) {
  SceneDescription s = base_scene();
  int mirror = test::add_material(s, MaterialDesc::Kind::Mirror);
  test::add_sphere(s, mirror, {0.0, 0.5, 0.0}, 1.0);
  // A large ellipsoidal mirror around everything catches the first one's reflection from the inside
  // (tests the transformed frame, its inverse-transpose normals and the flipped normal).
  test::add_sphere(s, mirror, {0.0, 0.0, 0.0}, 10.0,
                   glm::scale(glm::translate(glm::dmat4(1.0), {0.5, 0.0, -1.0}), {1.5, 1.0, 1.3}));
  check_path(s, {33.1, 30.2}, 1);
  check_path(s, {33.1, 30.2}, 2);
}

TEST(SpecularDifferentials, GlassSlabInAndOut) {
  SceneDescription s = base_scene();
  int glass = test::add_material(s, MaterialDesc::Kind::Glass, 1.5);
  // Top face (normal +y) at y = 0.5 and bottom face (normal -y) at y = 0.
  test::add_quad(s, glass,
                 glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0.5, 0}), glm::radians(10.0), glm::dvec3(0, 0, 1)),
                 {10, 10});
  test::add_quad(s, glass, glm::rotate(glm::dmat4(1.0), glm::radians(180.0), glm::dvec3(1, 0, 0)), {10, 10});
  check_path(s, {20.5, 50.25}, 1);
  check_path(s, {20.5, 50.25}, 2);
}

TEST(SpecularDifferentials, GlassSphereInAndOut) {
  SceneDescription s = base_scene();
  int glass = test::add_material(s, MaterialDesc::Kind::Glass, 1.5);
  test::add_sphere(s, glass, {0.0, 0.5, 0.0}, 1.0);
  check_path(s, {36.4, 28.9}, 1);
  check_path(s, {36.4, 28.9}, 2);
}

// A tube seen at an angle through its open end, with the ray hitting the inside: refraction with the
// normal flipped and the anisotropic frame of the cylinder.
TEST(SpecularDifferentials, GlassCylinderHitFromOutside) {
  SceneDescription s = base_scene();
  int glass = test::add_material(s, MaterialDesc::Kind::Glass, 1.33);
  test::add_cylinder(s, glass, 0.8, -1.0, 2.0, glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 0, 1)));
  check_path(s, {30.6, 33.3}, 1);
  check_path(s, {30.6, 33.3}, 2);
}

// A mesh mirror whose vertex normals lean outwards like a shallow bowl: the reflected differentials then
// depend on dn/dx from the interpolated shading normals. With uvs and without (the barycentric frame).
void check_mesh_mirror(bool with_uvs) {
  SceneDescription s = base_scene();
  int mirror = test::add_material(s, MaterialDesc::Kind::Mirror);
  ShapeDesc& m = test::push_shape(s, ShapeDesc::Kind::Mesh, mirror, glm::translate(glm::dmat4(1.0), {0, -0.5, 0}));
  m.mesh.positions = {{-3, 0, -3}, {-3, 0, 3}, {3, 0, 3}, {3, 0, -3}};
  m.mesh.normals = {{-0.4, 1, -0.3}, {-0.3, 1, 0.5}, {0.5, 1, 0.4}, {0.2, 1, -0.4}};
  if (with_uvs) m.mesh.uvs = {{0, 0}, {0, 2}, {3, 2}, {3, 0}};
  m.mesh.indices = {0, 1, 2, 0, 2, 3};
  test::add_sphere(s, mirror, {0.0, 0.0, 0.0}, 10.0,
                   glm::scale(glm::translate(glm::dmat4(1.0), {0.5, 0.0, -1.0}), {1.5, 1.0, 1.3}));
  check_path(s, {29.7, 55.2}, 1);
  check_path(s, {29.7, 55.2}, 2);
}

TEST(SpecularDifferentials, MeshMirrorWithInterpolatedNormals) { check_mesh_mirror(true); }
TEST(SpecularDifferentials, MeshMirrorWithInterpolatedNormalsAndNoUvs) { check_mesh_mirror(false); }

// Guards the glass tests against a path that never refracts: entering the sphere the first ray must go
// on into it (d . n_g < 0), not be mirrored away.
TEST(SpecularDifferentials, GlassPathReallyRefracts) {
  SceneDescription s = base_scene();
  int glass = test::add_material(s, MaterialDesc::Kind::Glass, 1.5);
  test::add_sphere(s, glass, {0.0, 0.5, 0.0}, 1.0);
  EmbreeScene scene(s);
  Camera cam(s.camera, 64, 64);
  auto rays = trace_chain(s, scene, cam, 36.4, 28.9, 1);
  ASSERT_EQ(rays.size(), 2u);
  // Entering the sphere the ray bends towards the normal, so it keeps going into the sphere (d . n < 0).
  auto hit = scene.intersect(rays[0].ray);
  ASSERT_TRUE(hit);
  EXPECT_LT(glm::dot(rays[1].ray.d, hit->ng), -0.1);
}

}  // namespace
}  // namespace tt
