#include "tracer/geometry/shapes_analytic.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "texture/core/error.h"

namespace tt {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Roots of a t^2 + 2 b t + c = 0 given the discriminant quarter-form disc4 = b^2 - a c >= 0, in the
// cancellation-free form: q = -(b + sign(b) sqrt(disc4)), roots q / a and c / q.
void roots(double a, double b, double c, double disc4, double& t0, double& t1) {
  double q = -(b + std::copysign(std::sqrt(disc4), b));
  t0 = q / a;
  t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
}

}  // namespace

AnalyticShape::AnalyticShape(const ShapeDesc& desc, int shape_index)
    : kind_(desc.kind),
      shape_(shape_index),
      material_(desc.material),
      to_world_(desc.transform),
      center_(desc.center),
      radius_(desc.radius),
      y_min_(desc.y_min),
      y_max_(desc.y_max),
      uv_scale_(desc.uv_scale) {
  linear_ = glm::dmat3(to_world_);
  double det = glm::determinant(linear_);
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) {
    throw Error("shapes[" + std::to_string(shape_index) + "].transform: singular matrix (determinant " +
                std::to_string(det) + "), expected an invertible transform");
  }
  to_object_ = glm::inverse(to_world_);
  normal_matrix_ = glm::transpose(glm::inverse(linear_));
  if (!(radius_ > 0.0)) {
    throw Error("shapes[" + std::to_string(shape_index) + "].radius: " + std::to_string(radius_) + ", expected > 0");
  }
  if (kind_ == ShapeDesc::Kind::Cylinder && !(y_max_ > y_min_)) {
    throw Error("shapes[" + std::to_string(shape_index) + "]: y_max " + std::to_string(y_max_) + " must exceed y_min " +
                std::to_string(y_min_));
  }
  if (uv_scale_.x == 0.0 || uv_scale_.y == 0.0) {
    throw Error("shapes[" + std::to_string(shape_index) + "].uv_scale: must be non-zero");
  }
}

std::optional<double> AnalyticShape::intersect(const glm::dvec3& ow, const glm::dvec3& dw, double tmin,
                                               double tmax) const {
  glm::dvec3 o = glm::dvec3(to_object_ * glm::dvec4(ow, 1.0));
  glm::dvec3 d = glm::dmat3(to_object_) * dw;
  if (kind_ == ShapeDesc::Kind::Sphere) {
    glm::dvec3 f = o - center_;
    double a = glm::dot(d, d), b = glm::dot(f, d), c = glm::dot(f, f) - radius_ * radius_;
    // b^2 - a c = a (r^2 - |f_perp|^2), with f_perp the part of f perpendicular to d: no cancellation
    // between two large numbers when the sphere is far away.
    glm::dvec3 perp = f - (b / a) * d;
    double disc4 = a * (radius_ * radius_ - glm::dot(perp, perp));
    if (!(disc4 >= 0.0) || !(a > 0.0)) return std::nullopt;
    double t0, t1;
    roots(a, b, c, disc4, t0, t1);
    if (t0 > tmin && t0 < tmax) return t0;
    if (t1 > tmin && t1 < tmax) return t1;
    return std::nullopt;
  }
  // Cylinder x^2 + z^2 = r^2, y in [y_min, y_max].
  double a = d.x * d.x + d.z * d.z, b = o.x * d.x + o.z * d.z, c = o.x * o.x + o.z * o.z - radius_ * radius_;
  if (!(a > 0.0)) return std::nullopt;   // parallel to the axis
  double cross = o.x * d.z - o.z * d.x;  // b^2 - a c = a r^2 - (o x d)_y^2, again free of cancellation
  double disc4 = a * radius_ * radius_ - cross * cross;
  if (!(disc4 >= 0.0)) return std::nullopt;
  double t0, t1;
  roots(a, b, c, disc4, t0, t1);
  for (double t : {t0, t1}) {
    if (!(t > tmin && t < tmax)) continue;
    double y = o.y + t * d.y;
    if (y >= y_min_ && y <= y_max_) return t;
  }
  return std::nullopt;
}

SurfaceHit AnalyticShape::frame(const glm::dvec3& ow, const glm::dvec3& dw, double t) const {
  glm::dvec3 o = glm::dvec3(to_object_ * glm::dvec4(ow, 1.0));
  glm::dvec3 d = glm::dmat3(to_object_) * dw;
  glm::dvec3 q = o + t * d;
  glm::dvec3 n, dpdu, dpdv, dndu, dndv;
  glm::dvec2 uv;
  if (kind_ == ShapeDesc::Kind::Sphere) {
    glm::dvec3 f = q - center_;
    n = f / glm::length(f);
    double phi = std::atan2(-n.z, n.x);
    if (phi < 0.0) phi += kTwoPi;
    double theta = std::acos(std::clamp(n.y, -1.0, 1.0));
    double st = std::sin(theta), ct = std::cos(theta), sp = std::sin(phi), cp = std::cos(phi);
    uv = {uv_scale_.x * phi / kTwoPi, uv_scale_.y * theta / std::numbers::pi};
    dpdu = (kTwoPi / uv_scale_.x) * radius_ * glm::dvec3(-st * sp, 0.0, -st * cp);
    dpdv = (std::numbers::pi / uv_scale_.y) * radius_ * glm::dvec3(ct * cp, -st, -ct * sp);
    dndu = dpdu / radius_;
    dndv = dpdv / radius_;
  } else {
    double phi = std::atan2(-q.z, q.x);
    if (phi < 0.0) phi += kTwoPi;
    double sp = std::sin(phi), cp = std::cos(phi), h = y_max_ - y_min_;
    n = {cp, 0.0, -sp};
    uv = {uv_scale_.x * phi / kTwoPi, uv_scale_.y * (y_max_ - q.y) / h};
    dpdu = (kTwoPi / uv_scale_.x) * radius_ * glm::dvec3(-sp, 0.0, -cp);
    dpdv = {0.0, -h / uv_scale_.y, 0.0};
    dndu = dpdu / radius_;
    dndv = glm::dvec3(0.0);
  }
  SurfaceHit hit;
  hit.t = t;
  hit.p = ow + t * dw;
  glm::dvec3 N = normal_matrix_ * n;
  hit.ng = hit.ns = glm::normalize(N);
  hit.uv = uv;
  hit.dpdu = linear_ * dpdu;
  hit.dpdv = linear_ * dpdv;
  hit.dndu = normalized_derivative(N, normal_matrix_ * dndu);
  hit.dndv = normalized_derivative(N, normal_matrix_ * dndv);
  hit.shape = shape_;
  hit.material = material_;
  return hit;
}

void AnalyticShape::bounds(glm::dvec3& lo, glm::dvec3& hi) const {
  glm::dvec3 a, b;
  if (kind_ == ShapeDesc::Kind::Sphere) {
    a = center_ - radius_;
    b = center_ + radius_;
  } else {
    a = {-radius_, y_min_, -radius_};
    b = {radius_, y_max_, radius_};
  }
  lo = glm::dvec3(1e300);
  hi = glm::dvec3(-1e300);
  for (int i = 0; i < 8; ++i) {
    glm::dvec3 corner{(i & 1) ? b.x : a.x, (i & 2) ? b.y : a.y, (i & 4) ? b.z : a.z};
    glm::dvec3 w = glm::dvec3(to_world_ * glm::dvec4(corner, 1.0));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
}

}  // namespace tt
