#pragma once
// A scene as read from a scene file, validated and with every name resolved to an index. This is the
// contract between the scene loader (scene_file.*) and the renderer (which builds Embree geometry and
// texture filters from it). Plain data, no behaviour.
//
// World space is right-handed with +y up. Angles are in degrees in files and here.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "tracer/scene/pixel_filter.h"
#include "texture/core/color_space.h"
#include "texture/core/wrap.h"
#include "texture/filters/filter_options.h"
#include "texture/prefilter/pyramid_kernel.h"

namespace tt {

struct Image;  // texture/image/image.h

struct CameraDesc {
  enum class Type { Perspective, Orthographic } type = Type::Perspective;
  glm::dvec3 eye{0.0, 1.0, 5.0};
  glm::dvec3 look_at{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_deg = 45.0;        // perspective: full vertical field of view
  double aperture = 0.0;        // perspective thin lens: lens radius in world units; 0 = pinhole
  double focus_distance = 0.0;  // thin lens: distance along the view axis in focus; 0 = |look_at - eye|
  double ortho_height = 2.0;    // orthographic: world-space height of the view
};

struct FilmDesc {
  int width = 512;
  int height = 512;
  int spp = 1;
  uint64_t seed = 0;
  std::string filter = "trilinear";             // default texture filter (a filter_catalog() name)
  FilterOptions filtering;                      // the filters' options; the file sets max_aniso
  PixelFilter pixel_filter = PixelFilter::Box;  // tracer/scene/pixel_filter.h
  int max_depth = 8;                            // specular bounces followed
  glm::dvec3 background{0.0};                   // radiance of rays that escape
};

// A 2D affine uv transform applied before lookup: uv' = scale * R(rotation) * uv + offset.
struct UvTransform {
  glm::dvec2 scale{1.0};
  double rotation_deg = 0.0;
  glm::dvec2 offset{0.0};
};

struct TextureDesc {
  enum class Kind {
    Image,    // `file`, read with `color`
    Checker,  // procedural, closed-form box-filtered (the footprint oracle): `checks`, `color_a/b`
    GeneratedChecker,
    GeneratedZonePlate,
    GeneratedUvGrid  // images made at load: `resolution`, `checks`
  } kind = Kind::Image;
  std::string name;
  std::string file;  // Image: absolute path (resolved against the scene file's folder)
  ColorSpaceChoice color = ColorSpaceChoice::Auto;
  WrapMode wrap;
  // Image and generated textures: the low-pass filter of their pyramid and rip-map (the scene file's
  // `mip_filter`); unset means box. A render's --mip-filter, when given, overrides it for every texture.
  std::optional<PyramidKernel> mip_filter;
  UvTransform uv;
  int checks = 8;           // checks per uv unit along each axis (Checker, GeneratedChecker, UvGrid)
  int resolution = 512;     // generated images: width = height
  glm::dvec3 color_a{0.9};  // checker colours, linear
  glm::dvec3 color_b{0.1};
  size_t budget_bytes = size_t(4) << 30;  // Image: largest storage the file may declare (--texture-budget)
  // Image: texels already decoded to linear light (images embedded in imported models); when set,
  // `file` only names the source in messages and `color` is not applied again.
  std::shared_ptr<const Image> texels;
};

struct MaterialDesc {
  enum class Kind { Diffuse, Mirror, Glass } kind = Kind::Diffuse;
  std::string name;
  glm::dvec3 albedo{0.8};         // diffuse: constant albedo, or the tint when `texture` >= 0
  int texture = -1;               // index into SceneDescription::textures, -1 for none
  glm::dvec3 reflectance{1.0};    // mirror and glass: tint of reflected light
  glm::dvec3 transmittance{1.0};  // glass: tint of refracted light
  double ior = 1.5;               // glass: index of refraction inside / outside
};

struct MeshData {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  // per vertex, or empty (flat shading)
  std::vector<glm::dvec2> uvs;      // per vertex, or empty (uv = 0, with a warning); the set textures read
  std::vector<glm::dvec2> uvs1;     // a second set kept from imported models (glTF TEXCOORD_1), or empty
  std::vector<uint32_t> indices;    // three per triangle
};

struct ShapeDesc {
  enum class Kind {
    Mesh,     // `mesh`, inline or from an OBJ file
    Quad,     // local xz-plane, centred, `size` (x, z), normal +y; uv = (x / sx + 1/2, z / sz + 1/2) * uv_scale
    Sphere,   // `center`, `radius`
    Cylinder  // open tube about the local y axis: `radius`, `y_min`, `y_max`
  } kind = Kind::Quad;
  int material = 0;           // index into SceneDescription::materials
  glm::dmat4 transform{1.0};  // object to world
  MeshData mesh;
  std::string file;  // Mesh from OBJ: its absolute path (for messages)
  glm::dvec2 size{1.0};
  glm::dvec2 uv_scale{1.0};  // Quad, Sphere, Cylinder: uv multiplied by this
  glm::dvec3 center{0.0};
  double radius = 1.0;
  double y_min = -1.0, y_max = 1.0;
};

struct LightDesc {
  enum class Kind { Point, Directional, Ambient } kind = Kind::Point;
  glm::dvec3 position{0.0};              // point
  glm::dvec3 direction{0.0, -1.0, 0.0};  // directional: the direction light travels
  glm::dvec3 intensity{1.0};             // point: W/sr-like intensity (falls off as 1/r^2); others: radiance
};

struct SceneDescription {
  std::string file;  // the scene file, for messages
  CameraDesc camera;
  FilmDesc film;
  std::vector<TextureDesc> textures;
  std::vector<MaterialDesc> materials;
  std::vector<ShapeDesc> shapes;
  std::vector<LightDesc> lights;
  std::vector<std::string> warnings;  // things that load but look unintended ("mesh has no uvs"), for the user
};

}  // namespace tt
