#include "tracer/scene/obj_geometry.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <tiny_obj_loader.h>

#include "texture/core/error.h"

namespace tt {

namespace {

// Corner c belongs to face c / 3 (the reader triangulates); material < -1 takes every face.
bool in_material(const tinyobj::shape_t& shape, size_t c, int material) {
  if (material < -1) return true;
  const size_t f = c / 3;
  return f < shape.mesh.material_ids.size() && shape.mesh.material_ids[f] == material;
}

// One indexed mesh from the faces whose material is `material` (every face when `material` < -1).
MeshData build_mesh(const tinyobj::ObjReader& reader, const std::string& path, int material,
                    std::vector<std::string>* warnings, MeshBudget& budget) {
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  bool all_normals = true, all_uvs = true;
  size_t corners = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (size_t c = 0; c < shape.mesh.indices.size(); ++c) {
      if (!in_material(shape, c, material)) continue;
      const tinyobj::index_t& idx = shape.mesh.indices[c];
      ++corners;
      all_normals = all_normals && idx.normal_index >= 0;
      all_uvs = all_uvs && idx.texcoord_index >= 0;
    }
  if (corners == 0) throw Error(path + ": the OBJ file has no faces");
  // The reader has triangulated, so three corners make a triangle. Vertices are counted once the
  // distinct (position, uv, normal) triples are known; there are at most `corners` of them.
  budget.take(0, corners / 3, path);
  const size_t vertex_count = attrib.vertices.size() / 3;

  MeshData mesh;
  std::map<std::tuple<int, int, int>, uint32_t> vertex_of;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (size_t c = 0; c < shape.mesh.indices.size(); ++c) {
      if (!in_material(shape, c, material)) continue;
      const tinyobj::index_t& idx = shape.mesh.indices[c];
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
  budget.take(mesh.positions.size(), 0, path);
  if (warnings) {
    if (!all_normals && !attrib.normals.empty())
      warnings->push_back(path + ": only some corners have normals; the mesh is flat shaded");
    if (!all_uvs && !attrib.texcoords.empty())
      warnings->push_back(path + ": only some corners have uvs; the mesh has none (uv = 0)");
  }
  return mesh;
}

}  // namespace

MeshData load_obj_geometry(const std::string& path, std::vector<std::string>* warnings, MeshBudget* budget) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the OBJ file");
  std::stringstream text;
  text << in.rdbuf();

  // Parsing from text skips `mtllib`: materials come from the scene file, not from the OBJ.
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text.str(), "", config)) throw Error(path + ": malformed OBJ: " + reader.Error());

  MeshBudget own;
  return build_mesh(reader, path, -2, warnings, budget ? *budget : own);
}

namespace {

// A map_Kd texture: the path relative to the MTL's folder with Windows backslashes turned into
// slashes; `-s` and `-o` become the uv transform, `-clamp on` the wrap. MTL's texture options act on
// OBJ's v-up coordinates, t = s v + o; ours is v' = 1 - v, so t' = 1 - t = s v' + (1 - s - o).
TextureDesc obj_texture(const tinyobj::material_t& m, const std::filesystem::path& dir, const std::string& path) {
  std::string name = m.diffuse_texname;
  for (char& c : name)
    if (c == '\\') c = '/';
  TextureDesc t;
  t.kind = TextureDesc::Kind::Image;
  t.name = path + ": " + m.name + ".map_Kd";
  t.file = (dir / name).lexically_normal().string();
  t.color = ColorSpaceChoice::SRGB;
  const tinyobj::texture_option_t& o = m.diffuse_texopt;
  t.uv.scale = glm::dvec2(o.scale[0], o.scale[1]);
  t.uv.offset = glm::dvec2(o.origin_offset[0], 1.0 - o.scale[1] - o.origin_offset[1]);
  if (o.clamp) t.wrap = {Wrap::Clamp, Wrap::Clamp};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(t.file, ec))
    throw Error(path + ": material '" + m.name + "': map_Kd '" + m.diffuse_texname + "' is not a file ('" + t.file +
                "')");
  return t;
}

}  // namespace

ImportedModel load_obj_model(const std::string& path, std::vector<std::string>* warnings, MeshBudget* budget) {
  MeshBudget own;
  MeshBudget& meshes = budget ? *budget : own;
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(path).parent_path();
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = dir.string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) throw Error(path + ": malformed OBJ: " + reader.Error());
  if (warnings && !reader.Warning().empty()) warnings->push_back(path + ": " + reader.Warning());
  ImportedModel model;
  const auto& mats = reader.GetMaterials();
  std::map<int, size_t> faces;  // material id -> face count
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (int id : shape.mesh.material_ids) ++faces[id < 0 || size_t(id) >= mats.size() ? -1 : id];
  for (const auto& [id, count] : faces) {
    MaterialDesc md;
    md.name = id < 0 ? "obj default material" : mats[size_t(id)].name;
    if (id >= 0) {
      const tinyobj::material_t& m = mats[size_t(id)];
      md.albedo = glm::dvec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
      if (!m.diffuse_texname.empty()) {
        md.texture = int(model.textures.size());
        model.textures.push_back(obj_texture(m, dir, path));
        md.albedo = glm::dvec3(1.0);  // map_Kd replaces Kd
      }
    }
    ShapeDesc sh;
    sh.kind = ShapeDesc::Kind::Mesh;
    sh.file = path;
    sh.material = int(model.materials.size());
    sh.mesh = build_mesh(reader, path, id, warnings, meshes);
    model.materials.push_back(md);
    if (model.shapes.empty()) model.bounds_min = model.bounds_max = sh.mesh.positions.front();
    for (const glm::dvec3& p : sh.mesh.positions) {
      model.bounds_min = glm::min(model.bounds_min, p);
      model.bounds_max = glm::max(model.bounds_max, p);
    }
    model.shapes.push_back(std::move(sh));
  }
  if (model.shapes.empty()) throw Error(path + ": the OBJ file has no faces");
  return model;
}

}  // namespace tt
