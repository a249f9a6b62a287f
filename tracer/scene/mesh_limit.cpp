#include "tracer/scene/mesh_limit.h"

#include "texture/core/error.h"

namespace tt {

namespace {

void check(uint64_t adding, uint64_t total, uint64_t limit, const char* one, const char* many,
           const std::string& what) {
  // total <= limit holds before the call, so limit - total cannot wrap (and total + adding is only printed).
  if (adding > limit - total)
    throw Error(what + ": " + std::to_string(adding) + " " +
                (adding == 1 ? one + std::string(" brings") : many + std::string(" bring")) + " the scene to " +
                std::to_string(total + adding) + ", more than the mesh limit of " + std::to_string(limit) + " " + many +
                " (--mesh-limit)");
}

}  // namespace

void MeshBudget::take(uint64_t vertices, uint64_t triangles, const std::string& what) {
  check(triangles, triangles_, limit_, "triangle", "triangles", what);
  check(vertices, vertices_, limit_, "vertex", "vertices", what);
  triangles_ += triangles;
  vertices_ += vertices;
}

}  // namespace tt
