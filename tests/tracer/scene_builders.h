#pragma once
// Small SceneDescription builders for the renderer's tests (scenes written in C++, no files).
#include <glm/gtc/matrix_transform.hpp>

#include "tracer/render/render.h"
#include "tracer/scene/scene_description.h"

namespace tt::test {

inline int add_material(SceneDescription& s, MaterialDesc::Kind kind, double ior = 1.5) {
  MaterialDesc m;
  m.kind = kind;
  m.ior = ior;
  m.name = "m" + std::to_string(s.materials.size());
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}

inline ShapeDesc& push_shape(SceneDescription& s, ShapeDesc::Kind kind, int material, const glm::dmat4& transform) {
  ShapeDesc q;
  q.kind = kind;
  q.material = material;
  q.transform = transform;
  s.shapes.push_back(q);
  return s.shapes.back();
}

inline ShapeDesc& add_quad(SceneDescription& s, int material, const glm::dmat4& transform, glm::dvec2 size,
                           glm::dvec2 uv_scale = glm::dvec2(1.0)) {
  ShapeDesc& q = push_shape(s, ShapeDesc::Kind::Quad, material, transform);
  q.size = size;
  q.uv_scale = uv_scale;
  return q;
}

inline ShapeDesc& add_sphere(SceneDescription& s, int material, glm::dvec3 center, double radius,
                             const glm::dmat4& transform = glm::dmat4(1.0)) {
  ShapeDesc& q = push_shape(s, ShapeDesc::Kind::Sphere, material, transform);
  q.center = center;
  q.radius = radius;
  return q;
}

inline ShapeDesc& add_cylinder(SceneDescription& s, int material, double radius, double y_min, double y_max,
                               const glm::dmat4& transform = glm::dmat4(1.0)) {
  ShapeDesc& q = push_shape(s, ShapeDesc::Kind::Cylinder, material, transform);
  q.radius = radius;
  q.y_min = y_min;
  q.y_max = y_max;
  return q;
}

// Rotation taking the quad's local +y normal to world +z (local z becomes world -y).
inline glm::dmat4 facing_plus_z(glm::dvec3 position) {
  return glm::rotate(glm::translate(glm::dmat4(1.0), position), glm::radians(90.0), glm::dvec3(1, 0, 0));
}

inline CameraDesc pinhole(glm::dvec3 eye, glm::dvec3 look_at, double fov_deg) {
  CameraDesc c;
  c.eye = eye;
  c.look_at = look_at;
  c.fov_deg = fov_deg;
  return c;
}

// The scene's options for a size x size image without AOVs, with the given samples and pixel filter.
inline RenderOptions film_options(const SceneDescription& s, int size, int spp, PixelSamples samples,
                                  PixelFilter pixel_filter) {
  RenderOptions o = options_from_scene(s);
  o.width = o.height = size;
  o.aovs.clear();
  o.spp = spp;
  o.samples = samples;
  o.pixel_filter = pixel_filter;
  return o;
}

}  // namespace tt::test
