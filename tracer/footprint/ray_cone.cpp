#include "tracer/footprint/ray_cone.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tt {

bool parse_footprint_method(const std::string& name, FootprintMethod* out) {
  if (name == "differentials")
    *out = FootprintMethod::Differentials;
  else if (name == "cones")
    *out = FootprintMethod::Cones;
  else if (name == "cones-aniso")
    *out = FootprintMethod::ConesAniso;
  else
    return false;
  return true;
}

std::string footprint_method_name(FootprintMethod m) {
  switch (m) {
    case FootprintMethod::Differentials: return "differentials";
    case FootprintMethod::Cones: return "cones";
    case FootprintMethod::ConesAniso: return "cones-aniso";
  }
  return "?";
}

RayCone camera_ray_cone(const CameraDesc& cam, int film_height) {
  if (cam.type == CameraDesc::Type::Orthographic) return {cam.ortho_height / film_height, 0.0};
  const double h = std::tan(0.5 * cam.fov_deg * 3.14159265358979323846 / 180.0);
  return {0.0, 2.0 * std::atan(h / film_height)};
}

namespace {

bool finite2(const glm::dvec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

double mean_curvature(const SurfaceHit& hit, const glm::dvec3& d) {
  const TangentToUv s(hit);
  if (!s.ok()) return 0.0;
  // B = P^T N; H = tr(G^-1 B) / 2 with G^-1 = [c -b; -b a] / det.
  const double b11 = glm::dot(hit.dpdu, hit.dndu), b12 = glm::dot(hit.dpdu, hit.dndv);
  const double b21 = glm::dot(hit.dpdv, hit.dndu), b22 = glm::dot(hit.dpdv, hit.dndv);
  const double trace = (s.c * b11 - s.b * b21 - s.b * b12 + s.a * b22) / s.det;
  double H = 0.5 * trace;
  if (glm::dot(hit.ns, d) > 0.0) H = -H;  // the stored normal faces away from the ray: flip with it
  return std::isfinite(H) ? H : 0.0;
}

RayCone reflect_ray_cone(const RayCone& in, double t_hit, double curvature) {
  const double w = cone_width_at(in, t_hit);
  return {w, in.spread + 2.0 * curvature * std::abs(w)};
}

RayCone refract_ray_cone(const RayCone& in, double t_hit, double curvature, double eta, double cos_i, double cos_t) {
  const double w = cone_width_at(in, t_hit);
  const double k = cos_t > 1e-6 ? eta * cos_i / cos_t : eta;  // grazing exit: the out-of-plane factor
  return {w, k * in.spread + (k - 1.0) * curvature * std::abs(w)};
}

Footprint cone_footprint(const SurfaceHit& hit, const glm::dvec3& d, double width, bool anisotropic) {
  Footprint fp;
  fp.uv = hit.uv;
  fp.dx = {1.0, 0.0};  // the fallback of surface_hit.h: the texture's average
  fp.dy = {0.0, 1.0};
  const TangentToUv s(hit);
  const double cos_theta = std::abs(glm::dot(hit.ng, d));
  if (!hit.uv_valid) {
    fp.dx = fp.dy = {0.0, 0.0};
    return fp;
  }
  if (!s.ok() || cos_theta < kGrazingCos || !std::isfinite(width)) return fp;
  const double w = std::abs(width), along = w / cos_theta;
  // t1: the ray's direction in the tangent plane (any tangent at normal incidence); t2 across it.
  glm::dvec3 t1 = d - glm::dot(d, hit.ng) * hit.ng;
  if (glm::dot(t1, t1) < 1e-20) t1 = hit.dpdu;
  t1 = glm::normalize(t1);
  const glm::dvec3 t2 = glm::cross(hit.ng, t1);
  const glm::dvec2 a = s(along * t1), b = s((anisotropic ? w : along) * t2);
  if (!finite2(a) || !finite2(b) || std::abs(a.x) + std::abs(a.y) + std::abs(b.x) + std::abs(b.y) > kMaxJacobian)
    return fp;
  fp.dx = a;
  fp.dy = b;
  return fp;
}

}  // namespace tt
