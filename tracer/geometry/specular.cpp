#include "tracer/geometry/specular.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tt {
namespace {

// Drops the differentials of `r` unless every one of them is finite.
void keep_if_finite(RayDifferential& r) {
  if (!(finite(r.dodx) && finite(r.dody) && finite(r.dddx) && finite(r.dddy))) {
    r.has_differentials = false;
    r.dodx = r.dody = r.dddx = r.dddy = glm::dvec3(0.0);
  }
}

RayDifferential start_at(const SurfaceHit& hit, const glm::dvec3& dir, bool with_diff, const HitDifferentials& diff,
                         double tmin) {
  RayDifferential out;
  out.ray.o = hit.p;
  out.ray.d = dir;
  out.ray.tmin = tmin;
  out.has_differentials = with_diff;
  if (with_diff) {
    out.dodx = diff.dpdx;
    out.dody = diff.dpdy;
  }
  return out;
}

}  // namespace

double fresnel_dielectric(double cos_i, double eta) {
  double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
  if (sin2_t >= 1.0) return 1.0;
  double cos_t = std::sqrt(1.0 - sin2_t);
  double rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  double rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

FacingNormal facing_normal(const glm::dvec3& d, const SurfaceHit& hit, const HitDifferentials& diff) {
  bool flip = glm::dot(d, hit.ns) > 0.0;
  double s = flip ? -1.0 : 1.0;
  return {s * hit.ns, s * diff.dndx, s * diff.dndy, flip};
}

RayDifferential reflect_ray(const RayDifferential& in, const SurfaceHit& hit, const HitDifferentials& diff,
                            double tmin) {
  const glm::dvec3& d = in.ray.d;
  FacingNormal f = facing_normal(d, hit, diff);
  double dn = glm::dot(d, f.n);
  glm::dvec3 r = glm::normalize(d - 2.0 * dn * f.n);
  bool with = in.has_differentials && diff.valid;
  RayDifferential out = start_at(hit, r, with, diff, tmin);
  if (with) {
    auto dr = [&](const glm::dvec3& ddx, const glm::dvec3& dndx) {
      double ddn = glm::dot(ddx, f.n) + glm::dot(d, dndx);
      return ddx - 2.0 * (dn * dndx + ddn * f.n);
    };
    out.dddx = dr(in.dddx, f.dndx);
    out.dddy = dr(in.dddy, f.dndy);
    keep_if_finite(out);
  }
  return out;
}

std::optional<RayDifferential> refract_ray(const RayDifferential& in, const SurfaceHit& hit,
                                           const HitDifferentials& diff, double eta, double tmin) {
  const glm::dvec3& d = in.ray.d;
  FacingNormal f = facing_normal(d, hit, diff);
  double ci = -glm::dot(d, f.n);
  double ct2 = 1.0 - eta * eta * (1.0 - ci * ci);
  if (ct2 < 0.0) return std::nullopt;
  double ct = std::sqrt(ct2);
  double mu = eta * ci - ct;
  glm::dvec3 t = glm::normalize(eta * d + mu * f.n);
  bool with = in.has_differentials && diff.valid && ct >= kGrazingCos;
  RayDifferential out = start_at(hit, t, with, diff, tmin);
  if (with) {
    const double dmu_dci = eta - eta * eta * ci / ct;
    auto dt = [&](const glm::dvec3& ddx, const glm::dvec3& dndx) {
      double dci = -(glm::dot(ddx, f.n) + glm::dot(d, dndx));
      return eta * ddx + mu * dndx + (dmu_dci * dci) * f.n;
    };
    out.dddx = dt(in.dddx, f.dndx);
    out.dddy = dt(in.dddy, f.dndy);
    keep_if_finite(out);
  }
  return out;
}

}  // namespace tt
