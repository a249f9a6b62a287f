#include "tracer/geometry/surface_hit.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tt {
namespace {

bool finite_bounded(const glm::dvec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::abs(v.x) <= kMaxJacobian && std::abs(v.y) <= kMaxJacobian;
}

// dp/dx on the tangent plane at the hit for one pixel axis (the transfer above); inv_nd = 1 / (n . d).
glm::dvec3 transfer(const glm::dvec3& d, double t, const glm::dvec3& n, double inv_nd, const glm::dvec3& dodx,
                    const glm::dvec3& dddx) {
  glm::dvec3 moved = dodx + t * dddx;
  double dtdx = -glm::dot(n, moved) * inv_nd;
  return moved + dtdx * d;
}

}  // namespace

HitDifferentials compute_differentials(const RayDifferential& rd, const SurfaceHit& hit) {
  HitDifferentials out;
  if (!rd.has_differentials) return out;
  const glm::dvec3& d = rd.ray.d;
  const double nd = glm::dot(hit.ng, d);
  if (!(std::abs(nd) >= kGrazingCos)) return out;
  const double inv_nd = 1.0 / nd;
  glm::dvec3 dpdx = transfer(d, hit.t, hit.ng, inv_nd, rd.dodx, rd.dddx);
  glm::dvec3 dpdy = transfer(d, hit.t, hit.ng, inv_nd, rd.dody, rd.dddy);
  if (!finite(dpdx) || !finite(dpdy)) return out;

  const TangentToUv solve(hit);
  if (!solve.ok()) return out;
  glm::dvec2 sx = solve(dpdx), sy = solve(dpdy);  // d(u, v)/dx and /dy of the parameterisation
  if (!finite_bounded(sx) || !finite_bounded(sy)) return out;

  out.valid = true;
  out.dpdx = dpdx;
  out.dpdy = dpdy;
  out.dndx = hit.dndu * sx.x + hit.dndv * sx.y;
  out.dndy = hit.dndu * sy.x + hit.dndv * sy.y;
  if (hit.uv_valid) {
    out.duvdx = sx;
    out.duvdy = sy;
  }
  if (!finite(out.dndx) || !finite(out.dndy)) return HitDifferentials{};
  return out;
}

Footprint hit_footprint(const SurfaceHit& hit, const HitDifferentials& diff) {
  Footprint fp;
  fp.uv = hit.uv;
  if (diff.valid) {
    fp.dx = diff.duvdx;
    fp.dy = diff.duvdy;
  } else {
    fp.dx = {1.0, 0.0};
    fp.dy = {0.0, 1.0};
  }
  return fp;
}

}  // namespace tt
