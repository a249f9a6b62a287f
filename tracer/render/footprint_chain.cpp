#include "tracer/render/footprint_chain.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "tracer/geometry/specular.h"

namespace tt {
namespace {

struct Next {
  RayDifferential ray;
  RayCone cone;
  SpecularEvent event = SpecularEvent::None;
};

// The specular continuation of `in` at `hit` the walk takes (see the header), with its cone; the event
// is None at a diffuse surface. `forced` (not None) asks for that event and gives None if it cannot
// happen (a refraction under total internal reflection).
Next continue_path(const SceneDescription& scene, const EmbreeScene& geometry, const RayDifferential& in,
                   const RayCone& cone, const SurfaceHit& hit, SpecularEvent forced) {
  Next out;
  const MaterialDesc& m = scene.materials[hit.material];
  if (m.kind == MaterialDesc::Kind::Diffuse) return out;
  const HitDifferentials diff = compute_differentials(in, hit);
  const double curvature = mean_curvature(hit, in.ray.d);
  std::optional<RayDifferential> refracted;
  double eta = 1.0;
  if (m.kind == MaterialDesc::Kind::Glass && forced != SpecularEvent::Reflect) {
    eta = glm::dot(in.ray.d, hit.ng) > 0.0 ? m.ior : 1.0 / m.ior;
    refracted = refract_ray(in, hit, diff, eta, geometry.epsilon());
  }
  if (refracted) {
    const glm::dvec3 n = facing_normal(in.ray.d, hit, diff).n;
    out.ray = *refracted;
    out.cone = refract_ray_cone(cone, hit.t, curvature, eta, std::abs(glm::dot(in.ray.d, n)),
                                std::abs(glm::dot(refracted->ray.d, n)));
    out.event = SpecularEvent::Refract;
    return out;
  }
  if (forced == SpecularEvent::Refract) return out;
  out.ray = reflect_ray(in, hit, diff, geometry.epsilon());
  out.cone = reflect_ray_cone(cone, hit.t, curvature);
  out.event = SpecularEvent::Reflect;
  return out;
}

}  // namespace

FootprintChainTracer::FootprintChainTracer(const SceneDescription& scene, const EmbreeScene& geometry, int width,
                                           int height, int spp)
    : scene_(scene),
      geometry_(geometry),
      camera_(scene.camera, width, height),
      scale_(spp_footprint_scale(spp)),
      cone_(camera_ray_cone(scene.camera, height)) {
  cone_.width *= scale_;
  cone_.spread *= scale_;
  methods_.reserve(kFootprintMethods);
  for (FootprintMethod m : kAllFootprintMethods) methods_.emplace_back(scene_, geometry_, no_textures_, m);
}

std::vector<ChainStep> FootprintChainTracer::walk(double x, double y) const {
  std::vector<ChainStep> chain;
  RayDifferential ray = camera_.generate(x, y);
  ray.scale_differentials(scale_);
  RayCone cone = cone_;
  for (int depth = 0;; ++depth) {
    auto hit = geometry_.intersect(ray.ray);
    if (!hit) break;
    ChainStep step;
    step.hit = *hit;
    step.ray = ray;
    step.cone = cone;
    const HitDifferentials diff = compute_differentials(ray, *hit);
    for (int i = 0; i < kFootprintMethods; ++i)
      step.footprint[size_t(i)] = methods_[size_t(i)].footprint_at(ray, cone, *hit, diff);
    Next next;
    if (depth < scene_.film.max_depth) next = continue_path(scene_, geometry_, ray, cone, *hit, SpecularEvent::None);
    step.leave = next.event;
    chain.push_back(step);
    if (next.event == SpecularEvent::None) break;
    ray = next.ray;
    cone = next.cone;
  }
  return chain;
}

std::vector<glm::dvec2> FootprintChainTracer::follow(const std::vector<ChainStep>& chain, double x, double y) const {
  std::vector<glm::dvec2> uv;
  RayDifferential ray = camera_.generate(x, y);
  RayCone cone = cone_;
  for (const ChainStep& step : chain) {
    auto hit = geometry_.intersect(ray.ray);
    if (!hit || hit->shape != step.hit.shape) break;
    uv.push_back(hit->uv);
    if (step.leave == SpecularEvent::None) break;
    Next next = continue_path(scene_, geometry_, ray, cone, *hit, step.leave);
    if (next.event != step.leave) break;
    ray = next.ray;
    cone = next.cone;
  }
  return uv;
}

double FootprintChainTracer::u_period(int shape) const {
  const ShapeDesc& s = scene_.shapes[size_t(shape)];
  const bool periodic = s.kind == ShapeDesc::Kind::Sphere || s.kind == ShapeDesc::Kind::Cylinder;
  return periodic ? std::abs(s.uv_scale.x) : 0.0;
}

std::vector<FdJacobian> FootprintChainTracer::finite_difference(const std::vector<ChainStep>& chain, double x, double y,
                                                                double h) const {
  std::vector<FdJacobian> out(chain.size());
  const auto xp = follow(chain, x + h, y), xm = follow(chain, x - h, y);
  const auto yp = follow(chain, x, y + h), ym = follow(chain, x, y - h);
  const auto xp2 = follow(chain, x + 2 * h, y), xm2 = follow(chain, x - 2 * h, y);
  const auto yp2 = follow(chain, x, y + 2 * h), ym2 = follow(chain, x, y - 2 * h);
  for (size_t k = 0; k < chain.size(); ++k) {
    bool all = true;
    for (const auto* v : {&xp, &xm, &yp, &ym, &xp2, &xm2, &yp2, &ym2}) all = all && v->size() > k;
    if (!all) continue;
    const double period = u_period(chain[k].hit.shape);
    auto diff = [&](glm::dvec2 a, glm::dvec2 b, double step) {
      glm::dvec2 d = a - b;
      if (period > 0.0) d.x -= period * std::round(d.x / period);
      return d * (scale_ / (2.0 * step));
    };
    FdJacobian& j = out[k];
    j.valid = true;
    j.dx = diff(xp[k], xm[k], h);
    j.dy = diff(yp[k], ym[k], h);
    const glm::dvec2 ex = diff(xp2[k], xm2[k], 2 * h) - j.dx, ey = diff(yp2[k], ym2[k], 2 * h) - j.dy;
    j.error_estimate = std::sqrt(glm::dot(ex, ex) + glm::dot(ey, ey)) / 3.0;
  }
  return out;
}

}  // namespace tt
