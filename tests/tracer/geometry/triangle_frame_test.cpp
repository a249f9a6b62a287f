// The shading normal of a triangle hit (EmbreeScene's triangle_frame): on a flat triangle (equal vertex
// normals, or none) it is one stored unit vector, the vertex normal or the winding's normal, the same bits
// at every point; on a curved one it is the normalized interpolation b0 n0 + b1 n1 + b2 n2 of the unit
// vertex normals. Rays from
// above at 200 random points of a 6 x 6 square of two triangles.
#include <gtest/gtest.h>

#include <bit>
#include <optional>
#include <random>

#include <glm/geometric.hpp>

#include "tests/support/same_bits.h"
#include "tests/tracer/scene_builders.h"
#include "tracer/geometry/embree_scene.h"

namespace tt {
namespace {

SceneDescription square(std::vector<glm::dvec3> normals) {
  SceneDescription s;
  const int m = test::add_material(s, MaterialDesc::Kind::Diffuse);
  ShapeDesc& mesh = test::push_shape(s, ShapeDesc::Kind::Mesh, m, glm::dmat4(1.0));
  mesh.mesh.positions = {{-3, 0, -3}, {-3, 0, 3}, {3, 0, 3}, {3, 0, -3}};
  mesh.mesh.normals = std::move(normals);
  mesh.mesh.indices = {0, 1, 2, 0, 2, 3};
  return s;
}

using test::same;

// Calls check(hit) for rays straight down onto random points of the square.
template <typename Check>
void for_hits(const SceneDescription& s, Check check) {
  const EmbreeScene scene(s);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> at(-2.9, 2.9);
  for (int i = 0; i < 200; ++i) {
    const Ray ray{{at(rng), 2.0, at(rng)}, {0.0, -1.0, 0.0}, 0.0, 1e300};
    const auto hit = scene.intersect(ray);
    ASSERT_TRUE(hit) << i;
    check(*hit);
  }
}

TEST(TriangleFrame, EqualVertexNormalsGiveOneUnitNormalEverywhere) {
  const glm::dvec3 n{0.3, 2.0, -0.1};  // not of unit length
  std::optional<glm::dvec3> first;
  for_hits(square({n, n, n, n}), [&](const SurfaceHit& hit) {
    if (!first) first = hit.ns;
    EXPECT_TRUE(same(hit.ns, *first)) << "the same bits at every point of both triangles";
    const glm::dvec3 unit = n / glm::length(n);  // a few ulps from it: normalized at load, then again
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(hit.ns[k], unit[k], 1e-15);
    EXPECT_EQ(hit.dndu, glm::dvec3(0.0));
    EXPECT_EQ(hit.dndv, glm::dvec3(0.0));
  });
}

TEST(TriangleFrame, NoVertexNormalsGiveTheWindingNormal) {
  for_hits(square({}), [&](const SurfaceHit& hit) {
    // This square's winding normal is exactly (0, 1, 0), which normalizing keeps.
    EXPECT_TRUE(same(hit.ns, glm::dvec3(0.0, 1.0, 0.0)));
    EXPECT_TRUE(same(hit.ng, hit.ns));
  });
}

TEST(TriangleFrame, DifferentVertexNormalsAreInterpolatedThenNormalized) {
  const std::vector<glm::dvec3> authored = {{-0.4, 1, -0.3}, {-0.3, 1, 0.5}, {0.5, 1, 0.4}, {0.2, 1, -0.4}};
  const std::vector<glm::dvec3> p = {{-3, 0, -3}, {-3, 0, 3}, {3, 0, 3}, {3, 0, -3}};
  std::vector<glm::dvec3> n;  // the scene keeps vertex normals of unit length
  for (const glm::dvec3& a : authored) n.push_back(a / glm::length(a));
  for_hits(square(authored), [&](const SurfaceHit& hit) {
    // Barycentrics of the hit in its triangle (0, 1, 2) or (0, 2, 3), from the positions in the plane.
    const bool first = hit.p.x - hit.p.z < 0.0;  // the diagonal 0-2 is x = z
    const glm::dvec3 &a = p[0], &b = first ? p[1] : p[2], &c = first ? p[2] : p[3];
    const glm::dvec2 e1{b.x - a.x, b.z - a.z}, e2{c.x - a.x, c.z - a.z}, q{hit.p.x - a.x, hit.p.z - a.z};
    const double det = e1.x * e2.y - e2.x * e1.y;
    const double b1 = (q.x * e2.y - e2.x * q.y) / det, b2 = (e1.x * q.y - q.x * e1.y) / det;
    const glm::dvec3 interpolated = (1.0 - b1 - b2) * n[0] + b1 * (first ? n[1] : n[2]) + b2 * (first ? n[2] : n[3]);
    // Barycentrics from Moller-Trumbore against these: a few ulps of the 6-unit square.
    const glm::dvec3 expected = glm::normalize(interpolated);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(hit.ns[k], expected[k], 1e-14);
    EXPECT_NE(hit.dndu, glm::dvec3(0.0));
  });
}

}  // namespace
}  // namespace tt
