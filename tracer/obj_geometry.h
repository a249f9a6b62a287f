#pragma once
// Wavefront OBJ geometry (positions, normals, uvs) as one indexed triangle mesh. Materials (MTL) are
// not read here.
//
// OBJ indexes positions, uvs and normals separately; the renderer wants one index per vertex, so every
// distinct (position, uv, normal) triple becomes one vertex. Polygons are fanned into triangles.
// OBJ puts v = 0 at the bottom of the image; this project puts it at the top row (texture/footprint.h),
// so every uv is stored as (u, 1 - v).
#include <string>
#include <vector>

#include "tracer/scene_description.h"

namespace tt {

// Throws Error naming the file (and tinyobjloader's line-level message) for a missing or malformed
// file, or one without triangles. When only some corners carry normals (or uvs) the mesh gets none of
// them, and a sentence saying so is appended to `warnings`.
MeshData load_obj_geometry(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace tt
