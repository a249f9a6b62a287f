#pragma once
// glTF 2.0 models (.gltf with external or embedded buffers, .glb) as scene pieces: textures, materials,
// meshes placed by the node hierarchy, and the first camera when there is one.
//
// What maps, and how:
//   - every node of the default scene (or of the first; or every root node when there are no scenes)
//     is walked with its matrix or T * R * S; each TRIANGLES primitive becomes one mesh shape whose
//     transform is the node's world matrix. Indexed and non-indexed primitives both work.
//   - base colour: pbrMetallicRoughness.baseColorFactor (linear) tints baseColorTexture (sRGB-decoded);
//     the texture's texCoord picks TEXCOORD_0 or TEXCOORD_1, and KHR_texture_transform (offset,
//     rotation, scale, texCoord override) is baked into that primitive's uvs. An affine map of the
//     vertex uvs is exact: barycentric interpolation and the uv Jacobian the renderer derives from the
//     triangle both commute with it.
//   - sampler wrapS / wrapT: REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT to our Repeat, Clamp, Mirror per
//     axis. The first sampler's minFilter names the model's default filter (see default_filter).
//   - glTF's uv (0, 0) is the image's top-left, which is already this project's convention.
// Everything else (other extensions, skins, morph targets, Draco, non-triangle modes, sparse accessors)
// is skipped with a warning naming it; a file that cannot be parsed, or whose accessors point outside
// their buffers, throws Error naming the file and the accessor.
#include <optional>
#include <string>
#include <vector>

#include "tracer/scene/mesh_limit.h"
#include "tracer/scene/scene_description.h"

namespace tt {

struct ImportedModel {
  std::vector<TextureDesc> textures;
  std::vector<MaterialDesc> materials;          // texture indices refer to `textures`
  std::vector<ShapeDesc> shapes;                // material indices refer to `materials`; transforms are model space
  std::optional<CameraDesc> camera;             // the first camera node, in model space
  std::string default_filter;                   // from the sampler's minFilter; empty when the model names none
  glm::dvec3 bounds_min{0.0}, bounds_max{0.0};  // of every transformed vertex (model space)
};

// The filter a glTF minFilter asks for: NEAREST -> point, LINEAR -> bilinear, *_MIPMAP_NEAREST ->
// mip-nearest, *_MIPMAP_LINEAR -> trilinear; empty for an unknown or absent (-1) value.
std::string filter_for_min_filter(int min_filter);

// Every primitive drawn (once per node that places it) takes its vertices and triangles, as its accessors
// declare them, from `budget` (a default-limit one of its own when null) before its data is read.
ImportedModel import_gltf(const std::string& path, std::vector<std::string>* warnings = nullptr,
                          MeshBudget* budget = nullptr);

}  // namespace tt
