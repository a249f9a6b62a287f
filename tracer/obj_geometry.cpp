#include "tracer/obj_geometry.h"

#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <tiny_obj_loader.h>

#include "texture/error.h"

namespace tt {

MeshData load_obj_geometry(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the OBJ file");
  std::stringstream text;
  text << in.rdbuf();

  // Parsing from text skips `mtllib`: materials come from the scene file, not from the OBJ.
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text.str(), "", config))
    throw Error(path + ": malformed OBJ: " + reader.Error());

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  bool all_normals = true, all_uvs = true;
  size_t corners = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (const tinyobj::index_t& idx : shape.mesh.indices) {
      ++corners;
      all_normals = all_normals && idx.normal_index >= 0;
      all_uvs = all_uvs && idx.texcoord_index >= 0;
    }
  if (corners == 0) throw Error(path + ": the OBJ file has no faces");
  const size_t vertex_count = attrib.vertices.size() / 3;

  MeshData mesh;
  std::map<std::tuple<int, int, int>, uint32_t> vertex_of;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (const tinyobj::index_t& idx : shape.mesh.indices) {
      if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= vertex_count)
        throw Error(path + ": a face refers to vertex " + std::to_string(idx.vertex_index + 1) + " of " +
                    std::to_string(vertex_count));
      const int n = all_normals ? idx.normal_index : -1;
      const int t = all_uvs ? idx.texcoord_index : -1;
      auto in_range = [](int i, size_t per_item, size_t total) { return i < 0 || (size_t(i) + 1) * per_item <= total; };
      if (!in_range(n, 3, attrib.normals.size()) || !in_range(t, 2, attrib.texcoords.size()))
        throw Error(path + ": a face refers to a normal or uv that the file does not define");
      const auto key = std::make_tuple(idx.vertex_index, t, n);
      auto [it, inserted] = vertex_of.try_emplace(key, uint32_t(mesh.positions.size()));
      if (inserted) {
        const size_t p = size_t(idx.vertex_index) * 3;
        mesh.positions.emplace_back(attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]);
        if (n >= 0) {
          const size_t q = size_t(n) * 3;
          mesh.normals.emplace_back(attrib.normals[q], attrib.normals[q + 1], attrib.normals[q + 2]);
        }
        if (t >= 0) {
          const size_t q = size_t(t) * 2;
          mesh.uvs.emplace_back(attrib.texcoords[q], 1.0 - attrib.texcoords[q + 1]);
        }
      }
      mesh.indices.push_back(it->second);
    }
  if (warnings) {
    if (!all_normals && !attrib.normals.empty())
      warnings->push_back(path + ": only some corners have normals; the mesh is flat shaded");
    if (!all_uvs && !attrib.texcoords.empty())
      warnings->push_back(path + ": only some corners have uvs; the mesh has none (uv = 0)");
  }
  return mesh;
}

}  // namespace tt
