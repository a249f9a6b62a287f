#pragma once
// Imported models as scenes: placing a model among other shapes, and a whole scene made around one
// model file for `tracer render model.glb`.
#include <string>

#include "tracer/scene/gltf_import.h"
#include "tracer/scene/scene_description.h"

namespace tt {

// True for the extensions `tracer render` reads as a model rather than a scene file: .gltf, .glb, .obj.
bool is_model_file(const std::string& path);

// A .obj (with its MTL) or a .gltf / .glb, by extension.
ImportedModel import_model(const std::string& path, std::vector<std::string>* warnings = nullptr,
                           MeshBudget* budget = nullptr);

// Appends the model's textures, materials and shapes to `scene` (re-indexing them), each shape placed
// by `transform` (model to world) after its own node transform.
void append_model(SceneDescription& scene, const ImportedModel& model, const glm::dmat4& transform);

// A scene holding only the model at `path`: the model's own first camera when it has one, otherwise a
// perspective camera looking down -z (slightly from above) at the bounds' centre from the distance at
// which the bounding sphere fills the 45-degree view; a directional light from over the camera's shoulder
// plus a dim ambient one so no face is black. The film's filter is the model's sampler choice. Its meshes
// may hold `mesh_limit` triangles and vertices together.
SceneDescription model_scene(const std::string& path, uint64_t mesh_limit = kDefaultMeshLimit);

// model_scene for model files, load_scene_file for everything else.
SceneDescription load_scene_or_model(const std::string& path, uint64_t mesh_limit = kDefaultMeshLimit);

}  // namespace tt
