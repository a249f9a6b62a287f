#include "tracer/scene/gltf_import.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "texture/core/color_space.h"
#include "texture/core/error.h"
#include "texture/image/image.h"

namespace tt {
namespace {

constexpr int kTriangles = 4;

class GltfReader {
 public:
  GltfReader(std::string path, std::vector<std::string>* warnings, MeshBudget& budget)
      : path_(std::move(path)), warnings_(warnings), budget_(budget) {}

  ImportedModel read() {
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const bool binary = path_.size() >= 4 && (path_.compare(path_.size() - 4, 4, ".glb") == 0 ||
                                              path_.compare(path_.size() - 4, 4, ".GLB") == 0);
    const bool ok =
        binary ? loader.LoadBinaryFromFile(&m_, &err, &warn, path_) : loader.LoadASCIIFromFile(&m_, &err, &warn, path_);
    if (!ok) throw Error(path_ + ": not a readable glTF 2.0 file: " + (err.empty() ? "unknown reason" : trim(err)));
    if (!warn.empty()) warn_("glTF reader: " + trim(warn));
    for (const std::string& e : m_.extensionsUsed)
      if (e != "KHR_texture_transform") warn_("extension " + e + " is not supported; ignored");
    if (!m_.skins.empty())
      warn_(std::to_string(m_.skins.size()) + " skin(s) are not supported; meshes are drawn in bind pose");
    for (const auto& mesh : m_.meshes)
      if (!mesh.weights.empty() || std::any_of(mesh.primitives.begin(), mesh.primitives.end(),
                                               [](const auto& p) { return !p.targets.empty(); })) {
        warn_("morph targets are not supported; mesh '" + mesh.name + "' is drawn without them");
        break;
      }
    textures();
    materials();
    nodes();
    if (out_.shapes.empty()) throw Error(path_ + ": the model has no triangle meshes to draw");
    return std::move(out_);
  }

 private:
  static std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }
  void warn_(const std::string& w) {
    if (warnings_) warnings_->push_back(path_ + ": " + w);
  }

  static Wrap wrap_of(int gl) {
    switch (gl) {
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::Clamp;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::Mirror;
      default: return Wrap::Repeat;
    }
  }

  // Decoded 8- or 16-bit texels (base colour: sRGB colour, linear alpha) in our float RGBA layout.
  std::shared_ptr<const Image> texels_of(const tinygltf::Image& im, const std::string& what) {
    if (im.width <= 0 || im.height <= 0 || im.component < 1 || im.component > 4 || (im.bits != 8 && im.bits != 16))
      throw Error(path_ + ": " + what + ": image could not be decoded (" + std::to_string(im.width) + "x" +
                  std::to_string(im.height) + ", " + std::to_string(im.component) + " channels)");
    const size_t n = size_t(im.width) * size_t(im.height) * size_t(im.component);
    if (im.image.size() < n * size_t(im.bits / 8)) throw Error(path_ + ": " + what + ": image data is truncated");
    auto img = std::make_shared<Image>(im.width, im.height, Texel(0.0f, 0.0f, 0.0f, 1.0f));
    const double max = im.bits == 8 ? 255.0 : 65535.0;
    for (size_t t = 0; t < size_t(im.width) * size_t(im.height); ++t) {
      float c[4] = {0, 0, 0, 1};
      for (int k = 0; k < im.component; ++k) {
        const size_t i = t * size_t(im.component) + size_t(k);
        uint32_t raw = im.bits == 8 ? im.image[i] : uint32_t(im.image[2 * i]) | (uint32_t(im.image[2 * i + 1]) << 8);
        c[k] = float(raw / max);
      }
      if (im.component <= 2) {  // grey (+ alpha)
        c[3] = im.component == 2 ? c[1] : 1.0f;
        c[1] = c[2] = c[0];
      }
      img->texels[t] = Texel(srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2]), c[3]);
    }
    return img;
  }

  void textures() {
    for (size_t i = 0; i < m_.textures.size(); ++i) {
      const tinygltf::Texture& t = m_.textures[i];
      TextureDesc d;
      d.kind = TextureDesc::Kind::Image;
      d.name = "gltf texture " + std::to_string(i) + (t.name.empty() ? "" : " '" + t.name + "'");
      d.color = ColorSpaceChoice::SRGB;
      if (t.source < 0 || size_t(t.source) >= m_.images.size())
        throw Error(path_ + ": textures[" + std::to_string(i) + "].source: " + std::to_string(t.source) +
                    " is not an image index; expected 0.." + std::to_string(int(m_.images.size()) - 1));
      const tinygltf::Image& im = m_.images[size_t(t.source)];
      d.file = im.uri.empty() || im.uri.rfind("data:", 0) == 0 ? path_ + " (images[" + std::to_string(t.source) + "])"
                                                               : im.uri;
      d.texels = texels_of(im, "images[" + std::to_string(t.source) + "]");
      if (t.sampler >= 0 && size_t(t.sampler) < m_.samplers.size()) {
        const tinygltf::Sampler& s = m_.samplers[size_t(t.sampler)];
        d.wrap = {wrap_of(s.wrapS), wrap_of(s.wrapT)};
        if (out_.default_filter.empty()) out_.default_filter = filter_for_min_filter(s.minFilter);
      }
      out_.textures.push_back(std::move(d));
    }
  }

  // Per material: which uv set its base colour reads and the KHR_texture_transform matrix (row-major
  // 2x3), applied to that set.
  struct UvChoice {
    int set = 0;
    glm::dmat2 a{1.0};
    glm::dvec2 b{0.0};
    bool identity = true;
  };
  std::vector<UvChoice> uv_choice_;

  void materials() {
    for (size_t i = 0; i < m_.materials.size(); ++i) {
      const tinygltf::Material& g = m_.materials[i];
      MaterialDesc d;
      d.kind = MaterialDesc::Kind::Diffuse;
      d.name = g.name.empty() ? "gltf material " + std::to_string(i) : g.name;
      const auto& f = g.pbrMetallicRoughness.baseColorFactor;
      if (f.size() >= 3) d.albedo = glm::dvec3(f[0], f[1], f[2]);
      const tinygltf::TextureInfo& ti = g.pbrMetallicRoughness.baseColorTexture;
      UvChoice c;
      if (ti.index >= 0) {
        if (size_t(ti.index) >= out_.textures.size())
          throw Error(path_ + ": materials[" + std::to_string(i) +
                      "].baseColorTexture.index: " + std::to_string(ti.index) + " is not a texture index");
        d.texture = ti.index;
        c.set = ti.texCoord;
        auto ext = ti.extensions.find("KHR_texture_transform");
        if (ext != ti.extensions.end()) texture_transform(ext->second, c);
      }
      if (!g.extensions.empty())
        for (const auto& [name, v] : g.extensions) warn_("material '" + d.name + "': extension " + name + " ignored");
      out_.materials.push_back(d);
      uv_choice_.push_back(c);
    }
  }

  // uv' = T R S uv. The rotation turns uv by -rotation in the u-right, v-down image plane: the spec's
  // "counter-clockwise" is as the image is seen, with v pointing down. The sample model
  // (TextureTransformTest) shows the green marker only with this sign; import_gltf_test checks it.
  static void texture_transform(const tinygltf::Value& v, UvChoice& c) {
    auto num = [](const tinygltf::Value& x) { return x.IsNumber() ? x.GetNumberAsDouble() : 0.0; };
    glm::dvec2 offset(0.0), scale(1.0);
    double rot = 0.0;
    if (v.Has("offset") && v.Get("offset").ArrayLen() == 2)
      offset = {num(v.Get("offset").Get(0)), num(v.Get("offset").Get(1))};
    if (v.Has("scale") && v.Get("scale").ArrayLen() == 2)
      scale = {num(v.Get("scale").Get(0)), num(v.Get("scale").Get(1))};
    if (v.Has("rotation")) rot = num(v.Get("rotation"));
    if (v.Has("texCoord") && v.Get("texCoord").IsInt()) c.set = v.Get("texCoord").GetNumberAsInt();
    const double co = std::cos(rot), si = std::sin(rot);
    const glm::dmat2 r(co, -si, si, co);  // columns: u' = cos u + sin v, v' = -sin u + cos v
    c.a = r * glm::dmat2(scale.x, 0.0, 0.0, scale.y);
    c.b = offset;
    c.identity = false;
  }

  // Bounds-checked view of one accessor: element i's bytes start at base + i * stride.
  struct View {
    const unsigned char* base = nullptr;
    size_t stride = 0, count = 0;
    int component = 0, type = 0;
    bool normalized = false;
  };
  View view(int index, const std::string& what) {
    const std::string at = what + " (accessors[" + std::to_string(index) + "])";
    if (index < 0 || size_t(index) >= m_.accessors.size()) throw Error(path_ + ": " + at + ": no such accessor");
    const tinygltf::Accessor& a = m_.accessors[size_t(index)];
    if (a.sparse.isSparse) throw Error(path_ + ": " + at + ": sparse accessors are not supported");
    if (a.bufferView < 0 || size_t(a.bufferView) >= m_.bufferViews.size())
      throw Error(path_ + ": " + at + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m_.buffers.size())
      throw Error(path_ + ": " + at + ": its buffer does not exist");
    const auto& data = m_.buffers[size_t(bv.buffer)].data;
    const int stride = a.ByteStride(bv);
    const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    const int ncomp = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (stride <= 0 || csize <= 0 || ncomp <= 0) throw Error(path_ + ": " + at + ": invalid component type or stride");
    const size_t elem = size_t(csize) * size_t(ncomp);
    const size_t start = bv.byteOffset + a.byteOffset;
    const size_t need = a.count == 0 ? 0 : size_t(stride) * (a.count - 1) + elem;
    if (start > data.size() || need > data.size() - start || a.byteOffset + need > bv.byteLength)
      throw Error(path_ + ": " + at + ": " + std::to_string(a.count) +
                  " elements reach past the end of their buffer (" + std::to_string(data.size()) + " bytes)");
    return {data.data() + start, size_t(stride), a.count, a.componentType, a.type, a.normalized};
  }
  static double component(const View& v, size_t i, int k) {
    const unsigned char* p = v.base + i * v.stride;
    switch (v.component) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p + 4 * k, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[k] / (v.normalized ? 255.0 : 1.0);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t s;
        std::memcpy(&s, p + 2 * k, 2);
        return s / (v.normalized ? 65535.0 : 1.0);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t u;
        std::memcpy(&u, p + 4 * k, 4);
        return u;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t b;
        std::memcpy(&b, p + k, 1);
        return v.normalized ? std::max(b / 127.0, -1.0) : b;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t s;
        std::memcpy(&s, p + 2 * k, 2);
        return v.normalized ? std::max(s / 32767.0, -1.0) : s;
      }
      default: return 0.0;
    }
  }
  template <class Vec, int N>
  std::vector<Vec> read_vec(int index, const std::string& what) {
    const View v = view(index, what);
    if (tinygltf::GetNumComponentsInType(uint32_t(v.type)) != N)
      throw Error(path_ + ": " + what + " (accessors[" + std::to_string(index) + "]): expected " + std::to_string(N) +
                  " components");
    std::vector<Vec> out(v.count);
    for (size_t i = 0; i < v.count; ++i)
      for (int k = 0; k < N; ++k) {
        const double x = component(v, i, k);
        if (!std::isfinite(x)) throw Error(path_ + ": " + what + ": element " + std::to_string(i) + " is not finite");
        out[i][k] = x;
      }
    return out;
  }

  void primitive(const tinygltf::Primitive& p, const std::string& what, const glm::dmat4& world) {
    if (p.mode != kTriangles && p.mode != -1) {
      warn_(what + ": primitive mode " + std::to_string(p.mode) + " is not supported (only TRIANGLES); skipped");
      return;
    }
    if (p.extensions.count("KHR_draco_mesh_compression")) {
      warn_(what + ": Draco compression is not supported; skipped");
      return;
    }
    auto attr = [&](const char* n) {
      auto it = p.attributes.find(n);
      return it == p.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0) {
      warn_(what + ": no POSITION attribute; skipped");
      return;
    }
    ShapeDesc sh;
    sh.kind = ShapeDesc::Kind::Mesh;
    sh.file = path_;
    sh.transform = world;
    MeshData& mesh = sh.mesh;
    // The counts the accessors declare (view() has checked they fit in their buffers); the last
    // incomplete triangle is dropped below, as here.
    const size_t declared_vertices = view(attr("POSITION"), what + ".POSITION").count;
    const size_t declared_corners = p.indices >= 0 ? view(p.indices, what + ".indices").count : declared_vertices;
    budget_.take(declared_vertices, declared_corners / 3, path_ + ": " + what);
    mesh.positions = read_vec<glm::dvec3, 3>(attr("POSITION"), what + ".POSITION");
    const size_t n = mesh.positions.size();
    if (attr("NORMAL") >= 0) mesh.normals = read_vec<glm::dvec3, 3>(attr("NORMAL"), what + ".NORMAL");
    if (attr("TEXCOORD_0") >= 0) mesh.uvs = read_vec<glm::dvec2, 2>(attr("TEXCOORD_0"), what + ".TEXCOORD_0");
    if (attr("TEXCOORD_1") >= 0) mesh.uvs1 = read_vec<glm::dvec2, 2>(attr("TEXCOORD_1"), what + ".TEXCOORD_1");
    if (!mesh.normals.empty() && mesh.normals.size() != n)
      throw Error(path_ + ": " + what + ": NORMAL count differs from POSITION count");
    for (auto* set : {&mesh.uvs, &mesh.uvs1})
      if (!set->empty() && set->size() != n)
        throw Error(path_ + ": " + what + ": TEXCOORD count differs from POSITION count");
    if (p.indices >= 0) {
      const View v = view(p.indices, what + ".indices");
      for (size_t i = 0; i < v.count; ++i) {
        const double k = component(v, i, 0);
        if (!(k >= 0.0 && k < double(n)))
          throw Error(path_ + ": " + what + ".indices: element " + std::to_string(i) + " is " +
                      std::to_string(uint64_t(k)) + "; expected an index below the " + std::to_string(n) + " vertices");
        mesh.indices.push_back(uint32_t(k));
      }
    } else {
      for (size_t i = 0; i < n; ++i) mesh.indices.push_back(uint32_t(i));
    }
    mesh.indices.resize(mesh.indices.size() / 3 * 3);
    if (mesh.indices.empty()) {
      warn_(what + ": no triangles; skipped");
      return;
    }
    if (p.material >= 0 && size_t(p.material) < out_.materials.size()) {
      sh.material = p.material;
      const UvChoice& c = uv_choice_[size_t(p.material)];
      if (c.set == 1) {
        if (mesh.uvs1.empty()) warn_(what + ": the material reads TEXCOORD_1, which the primitive lacks");
        std::swap(mesh.uvs, mesh.uvs1);  // the renderer reads `uvs`; the other set stays in `uvs1`
      } else if (c.set != 0) {
        warn_(what + ": TEXCOORD_" + std::to_string(c.set) + " is not supported; TEXCOORD_0 used");
      }
      if (!c.identity)
        for (glm::dvec2& uv : mesh.uvs) uv = c.a * uv + c.b;
    } else {
      sh.material = default_material();
    }
    for (const glm::dvec3& q : mesh.positions) {
      const glm::dvec3 w = glm::dvec3(world * glm::dvec4(q, 1.0));
      if (!grew_) out_.bounds_min = out_.bounds_max = w;
      grew_ = true;
      out_.bounds_min = glm::min(out_.bounds_min, w);
      out_.bounds_max = glm::max(out_.bounds_max, w);
    }
    out_.shapes.push_back(std::move(sh));
  }

  int default_material() {  // glTF's default: white diffuse
    if (default_material_ < 0) {
      MaterialDesc d;
      d.name = "gltf default material";
      d.albedo = glm::dvec3(1.0);
      default_material_ = int(out_.materials.size());
      out_.materials.push_back(d);
      uv_choice_.push_back({});
    }
    return default_material_;
  }

  static glm::dmat4 local_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major in both
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3)
      m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)
      m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
  }

  void camera(const tinygltf::Camera& c, const glm::dmat4& world) {
    CameraDesc d;
    d.eye = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
    d.look_at = d.eye + glm::dvec3(world * glm::dvec4(0, 0, -1, 0));
    d.up = glm::normalize(glm::dvec3(world * glm::dvec4(0, 1, 0, 0)));
    if (c.type == "orthographic") {
      d.type = CameraDesc::Type::Orthographic;
      d.ortho_height = 2.0 * c.orthographic.ymag;
    } else {
      d.fov_deg = c.perspective.yfov * 180.0 / std::numbers::pi;
    }
    out_.camera = d;
  }

  void node(int index, const glm::dmat4& parent, std::set<int>& path) {
    if (index < 0 || size_t(index) >= m_.nodes.size())
      throw Error(path_ + ": nodes[" + std::to_string(index) + "] does not exist");
    if (!path.insert(index).second) {
      warn_("nodes[" + std::to_string(index) + "] is its own ancestor; the cycle is cut there");
      return;
    }
    const tinygltf::Node& n = m_.nodes[size_t(index)];
    const glm::dmat4 world = parent * local_matrix(n);
    if (n.skin >= 0) warn_("nodes[" + std::to_string(index) + "]: skinning ignored");
    if (n.camera >= 0 && size_t(n.camera) < m_.cameras.size() && !out_.camera)
      camera(m_.cameras[size_t(n.camera)], world);
    if (n.mesh >= 0) {
      if (size_t(n.mesh) >= m_.meshes.size())
        throw Error(path_ + ": nodes[" + std::to_string(index) + "].mesh: no such mesh");
      const tinygltf::Mesh& mesh = m_.meshes[size_t(n.mesh)];
      for (size_t p = 0; p < mesh.primitives.size(); ++p)
        primitive(mesh.primitives[p], "meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]",
                  world);
    }
    for (int c : n.children) node(c, world, path);
    path.erase(index);
  }

  void nodes() {
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
      const size_t s = m_.defaultScene >= 0 && size_t(m_.defaultScene) < m_.scenes.size() ? size_t(m_.defaultScene) : 0;
      roots = m_.scenes[s].nodes;
    } else {
      std::vector<bool> child(m_.nodes.size(), false);
      for (const auto& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
      for (size_t i = 0; i < m_.nodes.size(); ++i)
        if (!child[i]) roots.push_back(int(i));
    }
    std::set<int> path;
    for (int r : roots) node(r, glm::dmat4(1.0), path);
  }

  std::string path_;
  std::vector<std::string>* warnings_;
  MeshBudget& budget_;
  tinygltf::Model m_;
  ImportedModel out_;
  int default_material_ = -1;
  bool grew_ = false;
};

}  // namespace

std::string filter_for_min_filter(int f) {
  switch (f) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: return "point";
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return "bilinear";
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return "mip-nearest";
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return "trilinear";
    default: return "";
  }
}

ImportedModel import_gltf(const std::string& path, std::vector<std::string>* warnings, MeshBudget* budget) {
  MeshBudget own;
  return GltfReader(path, warnings, budget ? *budget : own).read();
}

}  // namespace tt
