#pragma once
// Analytic spheres and open cylinders, intersected in double precision in their object space.
//
// Both use the azimuth phi = atan2(-z, x) in [0, 2 pi) about the object's y axis (so, seen from +z, u
// grows to the right and an image wraps upright), and v grows downwards from the top like an image's rows:
//
//  sphere (centre c, radius r), polar angle theta = acos((y - c.y) / r) from the north pole:
//     p = c + r (sin(theta) cos(phi), cos(theta), -sin(theta) sin(phi))
//     u = s_u phi / (2 pi),  v = s_v theta / pi                        (s = uv_scale)
//     dp/du = (2 pi / s_u) dp/dphi,  dp/dv = (pi / s_v) dp/dtheta,  n = (p - c) / r,  dn/du = dp/du / r, ...
//  cylinder (radius r, y in [y_min, y_max], open at both ends, hit from outside and inside):
//     p = (r cos(phi), y, -r sin(phi)),  u = s_u phi / (2 pi),  v = s_v (y_max - y) / (y_max - y_min)
//     dp/du = (2 pi / s_u) (-r sin(phi), 0, -r cos(phi)),  dp/dv = (0, -(y_max - y_min) / s_v, 0)
//     n = (cos(phi), 0, -sin(phi)),  dn/du = dp/du / r,  dn/dv = 0.
//
// World space: p by the object-to-world matrix M, tangents and their derivatives by its linear part L,
// normals by the inverse transpose N = L^-T (which keeps n perpendicular to every transformed tangent),
// renormalised; the derivative of the renormalised normal follows from ray.h's normalized_derivative.
// A ray (o, d) is mapped to object space without normalising d, so the ray parameter t is the same in
// both spaces.
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "tracer/scene/scene_description.h"
#include "tracer/geometry/surface_hit.h"

namespace tt {

class AnalyticShape {
 public:
  AnalyticShape(const ShapeDesc& desc, int shape_index);

  // The nearest t in (tmin, tmax) where the world-space ray o + t d meets the surface.
  std::optional<double> intersect(const glm::dvec3& o, const glm::dvec3& d, double tmin, double tmax) const;

  // The frame at parameter t of the ray (which must hit there).
  SurfaceHit frame(const glm::dvec3& o, const glm::dvec3& d, double t) const;

  // World-space bounding box (the transformed corners of the object-space box).
  void bounds(glm::dvec3& lo, glm::dvec3& hi) const;

 private:
  ShapeDesc::Kind kind_;
  int shape_;
  int material_;
  glm::dmat4 to_world_, to_object_;
  glm::dmat3 linear_, normal_matrix_;
  glm::dvec3 center_;
  double radius_, y_min_, y_max_;
  glm::dvec2 uv_scale_;
};

}  // namespace tt
