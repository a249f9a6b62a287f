#pragma once
// How much triangle geometry one scene may hold: every mesh of the scene (inline, OBJ, glTF, each glTF
// node instance counted again since each becomes its own Embree geometry) draws its vertices and
// triangles from one budget, and the mesh that would take either total past the limit is refused with
// its size before its data is copied or any Embree geometry is built.
//
// The default, 2^24 = 16,777,216 triangles (and as many vertices), is measured, not guessed
// (docs/scene-format.md, "Meshes"): a scene at the limit needs a few GB (the parsed file, the indexed mesh
// in doubles, Embree's buffers and BVH), the same order as the 4 GiB texture budget. A file that claims
// more is far more likely broken or hostile than a model this renderer should trace; a real one passes
// `--mesh-limit` with a larger number.
#include <cstdint>
#include <string>

namespace tt {

inline constexpr uint64_t kDefaultMeshLimit = uint64_t(1) << 24;

class MeshBudget {
 public:
  explicit MeshBudget(uint64_t limit = kDefaultMeshLimit) : limit_(limit) {}

  // Adds one mesh; `what` names it (file and key path or accessor). Throws Error, leaving the totals
  // unchanged, when the scene's vertices or triangles would exceed the limit:
  //   "<what>: 20000000 triangles bring the scene to 20000000, more than the mesh limit of 16777216
  //    triangles (--mesh-limit)"
  void take(uint64_t vertices, uint64_t triangles, const std::string& what);

  uint64_t limit() const { return limit_; }
  uint64_t vertices() const { return vertices_; }
  uint64_t triangles() const { return triangles_; }

 private:
  uint64_t limit_;
  uint64_t vertices_ = 0, triangles_ = 0;
};

}  // namespace tt
