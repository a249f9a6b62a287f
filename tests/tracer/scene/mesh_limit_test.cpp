// The scene's mesh limit: one budget of vertices and triangles shared by every mesh, refusing the mesh
// that would pass it with its size, at the exact boundary, without wrapping for absurd counts; and the
// default the loaders use when no limit is given.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "texture/core/error.h"
#include "tests/support/test_paths.h"
#include "tracer/scene/gltf_import.h"
#include "tracer/scene/mesh_limit.h"
#include "tracer/scene/obj_geometry.h"

namespace tt {
namespace {

std::string refusal(MeshBudget& b, uint64_t vertices, uint64_t triangles, const std::string& what) {
  try {
    b.take(vertices, triangles, what);
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MeshLimit, TotalsMayReachTheLimitExactlyButNotPassIt) {
  MeshBudget b(10);
  b.take(6, 6, "a");
  b.take(4, 4, "b");  // 10 of 10: still within
  EXPECT_EQ(b.triangles(), 10u);
  EXPECT_EQ(refusal(b, 0, 1, "c.obj"),
            "c.obj: 1 triangle brings the scene to 11, more than the mesh limit of 10 triangles (--mesh-limit)");
  EXPECT_EQ(refusal(b, 1, 0, "d"),
            "d: 1 vertex brings the scene to 11, more than the mesh limit of 10 vertices (--mesh-limit)");
  // A refused mesh takes nothing: the totals are what the accepted meshes hold.
  EXPECT_EQ(b.vertices(), 10u);
  EXPECT_EQ(b.triangles(), 10u);
}

TEST(MeshLimit, TrianglesAreCheckedBeforeVerticesAndNeitherIsTakenOnRefusal) {
  MeshBudget b(5);
  EXPECT_NE(refusal(b, 3, 6, "m").find("6 triangles"), std::string::npos);
  EXPECT_EQ(b.vertices(), 0u);  // the vertices were not taken either
  EXPECT_NE(refusal(b, 6, 3, "m").find("6 vertices"), std::string::npos);
  EXPECT_EQ(b.triangles(), 0u);
}

TEST(MeshLimit, CountsNearTheTopOfUint64DoNotWrapPastTheCheck) {
  // With a naive total + adding > limit the sum would wrap to a small number and pass.
  const uint64_t max = std::numeric_limits<uint64_t>::max();
  MeshBudget b(1000);
  b.take(10, 10, "first");
  EXPECT_NE(refusal(b, 0, max, "huge").find("more than the mesh limit of 1000 triangles"), std::string::npos);
  EXPECT_NE(refusal(b, max - 5, 0, "huge").find("more than the mesh limit of 1000 vertices"), std::string::npos);
  EXPECT_EQ(b.triangles(), 10u);
}

TEST(MeshLimit, DefaultIsTwoToTheTwentyFour) {
  EXPECT_EQ(kDefaultMeshLimit, uint64_t(16777216));
  EXPECT_EQ(MeshBudget().limit(), kDefaultMeshLimit);
}

TEST(MeshLimit, LoadersDrawFromTheBudgetTheyAreGiven) {
  const std::string models = test::source_dir() + "/tests/bad_inputs/models";
  MeshBudget b(100);
  load_obj_geometry(models + "/tetra.obj", nullptr, &b);
  EXPECT_EQ(b.triangles(), 4u);  // tetra.obj: 4 vertices, 4 triangles
  EXPECT_EQ(b.vertices(), 4u);
  import_gltf(models + "/tetra3.gltf", nullptr, &b);
  EXPECT_EQ(b.triangles(), 4u + 12u);  // one tetrahedron placed by three nodes
  EXPECT_EQ(b.vertices(), 4u + 12u);
  // Without a budget each loader has one of the default size, so these small files always load.
  EXPECT_EQ(load_obj_geometry(models + "/tetra.obj").indices.size(), 12u);
}

}  // namespace
}  // namespace tt
