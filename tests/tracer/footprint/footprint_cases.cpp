#include "tests/tracer/footprint/footprint_cases.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "tests/tracer/scene_builders.h"
#include "texture/core/lod.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/footprint/surface_texture.h"

namespace tt::test {
namespace {

constexpr double kPi = std::numbers::pi;

// ---- The closed forms ------------------------------------------------------------------------------
//
// The pinhole ray through film position (x, y), as camera.h defines it: D = w + sx r + sy u (not
// normalised: the hit point does not depend on |D|), dD/dx = (2 a h / W) r, dD/dy = -(2 h / H) u.
struct PinholeRay {
  glm::dvec3 e, D, dDdx, dDdy;
};

PinholeRay pinhole_ray(const CameraDesc& c, int W, int H, double x, double y) {
  const glm::dvec3 w = glm::normalize(c.look_at - c.eye), r = glm::normalize(glm::cross(w, c.up)), u = glm::cross(r, w);
  const double h = std::tan(0.5 * c.fov_deg * kPi / 180.0), a = double(W) / H;
  const double sx = (2.0 * x / W - 1.0) * a * h, sy = (1.0 - 2.0 * y / H) * h;
  return {c.eye, w + sx * r + sy * u, (2.0 * a * h / W) * r, (-2.0 * h / H) * u};
}

// The hit p = e + s D on a surface with normal n at p moves, for a change dD of the direction, by
// dp = s (dD - (n . dD) / (n . D) D): differentiate n . (p(x) - p0) = 0 along the surface, to first order
// (exact for the derivative). Holds for the plane, and for the sphere and the cylinder with their normal.
glm::dvec3 hit_derivative(double s, const glm::dvec3& D, const glm::dvec3& dD, const glm::dvec3& n) {
  return s * (dD - (glm::dot(n, dD) / glm::dot(n, D)) * D);
}

// A quad's uv as an affine function of the world point: u = su (x_l / sx + 1/2), v = sv (z_l / sz + 1/2)
// in its local frame (scene_description.h), local = T^-1 p.
struct QuadUv {
  glm::dmat4 to_local;
  glm::dvec2 size, scale;
  glm::dvec2 at(const glm::dvec3& p) const {
    const glm::dvec3 l = glm::dvec3(to_local * glm::dvec4(p, 1.0));
    return {scale.x * (l.x / size.x + 0.5), scale.y * (l.z / size.y + 0.5)};
  }
  glm::dvec2 along(const glm::dvec3& dp) const {
    const glm::dvec3 l = glm::dmat3(to_local) * dp;
    return {scale.x * l.x / size.x, scale.y * l.z / size.y};
  }
};

QuadUv quad_uv(const ShapeDesc& q) { return {glm::inverse(q.transform), q.size, q.uv_scale}; }

// The plane of a quad: a point and the unit normal (local +y).
void quad_plane(const ShapeDesc& q, glm::dvec3& p0, glm::dvec3& n) {
  p0 = glm::dvec3(q.transform * glm::dvec4(0, 0, 0, 1));
  n = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(q.transform))) * glm::dvec3(0, 1, 0));
}

// J on a quad for the ray e + s D (any straight ray family with its direction derivatives).
std::optional<Jacobian> quad_jacobian(const ShapeDesc& q, const PinholeRay& r) {
  glm::dvec3 p0, n;
  quad_plane(q, p0, n);
  const double nd = glm::dot(n, r.D);
  if (nd == 0.0) return std::nullopt;
  const double s = glm::dot(n, p0 - r.e) / nd;
  if (!(s > 0.0)) return std::nullopt;
  const QuadUv map = quad_uv(q);
  const glm::dvec3 p = r.e + s * r.D;
  return Jacobian{map.at(p), map.along(hit_derivative(s, r.D, r.dDdx, n)),
                  map.along(hit_derivative(s, r.D, r.dDdy, n))};
}

// Sphere uv (shapes_analytic.cpp): u = su phi / 2 pi, phi = atan2(-n_z, n_x) in [0, 2 pi); v = sv theta / pi,
// theta = acos(n_y), n = (p - c) / r. Differentiating:
//   d phi = (n_z dn_x - n_x dn_z) / (n_x^2 + n_z^2),   d theta = -dn_y / sqrt(1 - n_y^2),   dn = dp / r.
glm::dvec2 sphere_uv(const glm::dvec3& n, glm::dvec2 scale) {
  double phi = std::atan2(-n.z, n.x);
  if (phi < 0.0) phi += 2.0 * kPi;
  return {scale.x * phi / (2.0 * kPi), scale.y * std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
}
glm::dvec2 sphere_duv(const glm::dvec3& n, const glm::dvec3& dn, glm::dvec2 scale) {
  const double dphi = (n.z * dn.x - n.x * dn.z) / (n.x * n.x + n.z * n.z);
  const double dtheta = -dn.y / std::sqrt(1.0 - n.y * n.y);
  return {scale.x * dphi / (2.0 * kPi), scale.y * dtheta / kPi};
}

// ---- Scenes ----------------------------------------------------------------------------------------

SceneDescription base_scene(const CameraDesc& cam) {
  SceneDescription s;
  s.film.width = s.film.height = kCaseResolution;
  s.film.max_depth = 8;
  s.camera = cam;
  return s;
}

// A big quad whose uv runs one unit per `world_per_uv` world units.
ShapeDesc& ground(SceneDescription& s, int material, const glm::dmat4& transform, double size, double world_per_uv) {
  return add_quad(s, material, transform, {size, size}, glm::dvec2(size / world_per_uv));
}

// A case whose scene has a specular material (index 0) and a diffuse one (index 1), seen through `cam`.
FootprintCase specular_case(const std::string& name, const CameraDesc& cam, MaterialDesc::Kind kind, double ior = 1.5) {
  FootprintCase c;
  c.name = name;
  c.scene = base_scene(cam);
  add_material(c.scene, kind, ior);
  add_material(c.scene, MaterialDesc::Kind::Diffuse);
  return c;
}
constexpr int kSpecular = 0, kDiffuse = 1;

}  // namespace

double chosen_level(const glm::dvec2& dx, const glm::dvec2& dy) {
  const double lod = lod_from_width(footprint_width_texels(Footprint{{0, 0}, dx, dy}, kTextureSize, kTextureSize));
  return std::clamp(lod, 0.0, std::log2(double(kTextureSize)));
}

double minor_level(const glm::dvec2& dx, const glm::dvec2& dy) {
  const TextureLookupInfo info = footprint_info(Footprint{{0, 0}, dx, dy}, kTextureSize, kTextureSize);
  return std::clamp(info.lod - std::log2(info.aniso), 0.0, std::log2(double(kTextureSize)));
}

// ---- Closed-form cases -----------------------------------------------------------------------------

// A plane facing the camera at distance 4 (30 degree view), one uv unit per 2 world units: J is constant,
// 4 * 2 tan(15) / 32 / 2 = 0.0335 uv per pixel, 17 texels of 512 (level 4.1).
FootprintCase facing_plane_case() { return tilted_plane_case(0.0); }

// The same plane turned by `degrees` about the camera's horizontal axis: at the image centre the view
// axis meets it at that angle from its normal. Rows above the horizon (at 85 degrees, those looking more
// than 5 degrees up) miss it.
FootprintCase tilted_plane_case(double degrees) {
  FootprintCase c;
  c.name = degrees == 0.0 ? "facing-plane" : "tilted-" + std::to_string(int(degrees));
  c.scene = base_scene(pinhole({0, 0, 4}, {0, 0, 0}, 30.0));
  const int m = add_material(c.scene, MaterialDesc::Kind::Diffuse);
  const glm::dmat4 t = glm::rotate(facing_plus_z({0, 0, 0}), glm::radians(-degrees), glm::dvec3(1, 0, 0));
  ground(c.scene, m, t, 400.0, 2.0);
  c.shape = 0;
  c.closed_form = [s = c.scene](double x, double y) {
    return quad_jacobian(s.shapes[0], pinhole_ray(s.camera, kCaseResolution, kCaseResolution, x, y));
  };
  return c;
}

// A unit sphere 4 units away filling most of a 40 degree view. p from the ray's quadratic (the nearer
// root), J = duv/dp dp/dx by the formulas above.
FootprintCase sphere_case() {
  FootprintCase c;
  c.name = "sphere";
  c.scene = base_scene(pinhole({0, 0.5, 4}, {0, 0, 0}, 35.0));
  const int m = add_material(c.scene, MaterialDesc::Kind::Diffuse);
  add_sphere(c.scene, m, {0, 0, 0}, 1.0).uv_scale = {4.0, 2.0};
  c.closed_form = [s = c.scene](double x, double y) -> std::optional<Jacobian> {
    const ShapeDesc& sp = s.shapes[0];
    const PinholeRay r = pinhole_ray(s.camera, kCaseResolution, kCaseResolution, x, y);
    const glm::dvec3 f = r.e - sp.center;
    const double a = glm::dot(r.D, r.D), b = glm::dot(f, r.D), q = glm::dot(f, f) - sp.radius * sp.radius;
    const double disc = b * b - a * q;
    if (!(disc > 0.0)) return std::nullopt;
    const double t = (-b - std::sqrt(disc)) / a;
    const glm::dvec3 n = (r.e + t * r.D - sp.center) / sp.radius;
    auto duv = [&](const glm::dvec3& dD) {
      return sphere_duv(n, hit_derivative(t, r.D, dD, n) / sp.radius, sp.uv_scale);
    };
    return Jacobian{sphere_uv(n, sp.uv_scale), duv(r.dDdx), duv(r.dDdy)};
  };
  return c;
}

// The camera inside a tube of radius 1 (axis y, from y = -1 to 30), looking along it and a little to the
// side: the wall is seen at every angle from steep to grazing. Cylinder uv (shapes_analytic.cpp):
// u = su phi / 2 pi with phi = atan2(-z, x), v = sv (y_max - y) / (y_max - y_min); p from the quadratic in
// x, z (the root ahead: the camera is inside), dp/dx with the normal (x, 0, z).
FootprintCase cylinder_inside_case() {
  FootprintCase c;
  c.name = "cylinder-inside";
  CameraDesc cam = pinhole({0.2, 0, 0.1}, {0.4, 6, 0}, 70.0);
  cam.up = {0, 0, 1};
  c.scene = base_scene(cam);
  const int m = add_material(c.scene, MaterialDesc::Kind::Diffuse);
  add_cylinder(c.scene, m, 1.0, -1.0, 30.0).uv_scale = {4.0, 31.0};
  c.closed_form = [s = c.scene](double x, double y) -> std::optional<Jacobian> {
    const ShapeDesc& cy = s.shapes[0];
    const PinholeRay r = pinhole_ray(s.camera, kCaseResolution, kCaseResolution, x, y);
    const double a = r.D.x * r.D.x + r.D.z * r.D.z, b = r.e.x * r.D.x + r.e.z * r.D.z;
    const double q = r.e.x * r.e.x + r.e.z * r.e.z - cy.radius * cy.radius;
    if (!(a > 0.0)) return std::nullopt;
    const double t = (-b + std::sqrt(b * b - a * q)) / a;
    const glm::dvec3 p = r.e + t * r.D, n{p.x, 0.0, p.z};
    if (!(p.y >= cy.y_min && p.y <= cy.y_max)) return std::nullopt;
    double phi = std::atan2(-p.z, p.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    const double len = cy.y_max - cy.y_min;
    auto duv = [&](const glm::dvec3& dD) {
      const glm::dvec3 dp = hit_derivative(t, r.D, dD, n);
      const double dphi = (p.z * dp.x - p.x * dp.z) / (p.x * p.x + p.z * p.z);
      return glm::dvec2(cy.uv_scale.x * dphi / (2.0 * kPi), -cy.uv_scale.y * dp.y / len);
    };
    return Jacobian{
        {cy.uv_scale.x * phi / (2.0 * kPi), cy.uv_scale.y * (cy.y_max - p.y) / len}, duv(r.dDdx), duv(r.dDdy)};
  };
  return c;
}

// A flat mirror turned 45 degrees shows a plane that is behind and beside the camera. The reflected rays
// are the rays of a virtual pinhole: the eye mirrored through the mirror's plane, e' = e - 2 ((e - m) . n) n,
// and every direction mirrored, D' = D - 2 (D . n) n (dD' likewise, the map being linear). So J is the
// plane's closed form for that camera.
FootprintCase flat_mirror_case() {
  FootprintCase c = specular_case("flat-mirror", pinhole({0, 0, 4}, {0, 0, 0}, 30.0), MaterialDesc::Kind::Mirror);
  // Mirror through the origin with normal (1, 0, 1) / sqrt 2: the view (-z) leaves along +x.
  add_quad(c.scene, kSpecular,
           glm::rotate(glm::dmat4(1.0), glm::radians(45.0), glm::dvec3(0, 1, 0)) * facing_plus_z({0, 0, 0}), {40, 40});
  // The target: a plane at x = 5 facing -x (Rz(90) takes the quad's +y there), turned 20 degrees about y.
  const glm::dmat4 wall =
      glm::rotate(glm::rotate(glm::translate(glm::dmat4(1.0), {5, 0, 0}), glm::radians(20.0), glm::dvec3(0, 1, 0)),
                  glm::radians(90.0), glm::dvec3(0, 0, 1));
  ground(c.scene, kDiffuse, wall, 400.0, 2.0);
  c.step = 1;
  c.shape = 1;
  c.closed_form = [s = c.scene](double x, double y) -> std::optional<Jacobian> {
    glm::dvec3 m0, mn;
    quad_plane(s.shapes[0], m0, mn);
    PinholeRay r = pinhole_ray(s.camera, kCaseResolution, kCaseResolution, x, y);
    auto mirror_vec = [&](const glm::dvec3& v) { return v - 2.0 * glm::dot(v, mn) * mn; };
    r.e -= 2.0 * glm::dot(r.e - m0, mn) * mn;
    r.D = mirror_vec(r.D);
    r.dDdx = mirror_vec(r.dDdx);
    r.dDdy = mirror_vec(r.dDdy);
    return quad_jacobian(s.shapes[1], r);
  };
  return c;
}

// A horizontal glass slab (index n, thickness T, faces at y = 1 and y = 1 - T) over a textured ground at
// y = 0, seen from above at an angle. A ray of unit direction d with horizontal part d_h, s = |d_h| =
// sin(theta), crosses the air (A = e_y - T in height, above and below the slab) at slope s / cos(theta) and
// the glass at tan(theta_t) with sin(theta_t) = s / n (Snell), so it lands at
//     g = e_h + d_h L(s),    L(s) = A / sqrt(1 - s^2) + T / (n sqrt(1 - s^2 / n^2))
// (the second term: T tan(theta_t) / s). Differentiating, with ds = d_h . dd_h / s,
//     dg = dd_h L(s) + d_h (d_h . dd_h) [A (1 - s^2)^(-3/2) + T / n^3 (1 - s^2 / n^2)^(-3/2)],
// regular at s = 0; dd comes from the camera's dD through the normalisation (ray.h).
FootprintCase glass_slab_case() {
  const double ior = 1.5, T = 0.6, top = 1.0;
  FootprintCase c = specular_case("glass-slab", pinhole({0, 3, 3}, {0, 0, -1}, 40.0), MaterialDesc::Kind::Glass, ior);
  add_quad(c.scene, kSpecular, glm::translate(glm::dmat4(1.0), {0, top, 0}), {400, 400});
  add_quad(c.scene, kSpecular, glm::rotate(glm::translate(glm::dmat4(1.0), {0, top - T, 0}), kPi, glm::dvec3(1, 0, 0)),
           {400, 400});
  ground(c.scene, kDiffuse, glm::dmat4(1.0), 40.0, 2.0);
  c.step = 2;
  c.shape = 2;
  c.closed_form = [s = c.scene, ior, T](double x, double y) -> std::optional<Jacobian> {
    const PinholeRay r = pinhole_ray(s.camera, kCaseResolution, kCaseResolution, x, y);
    const glm::dvec3 d = glm::normalize(r.D);
    if (!(d.y < 0.0)) return std::nullopt;
    const double A = r.e.y - T, s2 = d.x * d.x + d.z * d.z, n = ior;
    const double L = A / std::sqrt(1.0 - s2) + T / (n * std::sqrt(1.0 - s2 / (n * n)));
    const double K = A / std::pow(1.0 - s2, 1.5) + T / (n * n * n * std::pow(1.0 - s2 / (n * n), 1.5));
    const glm::dvec3 dh{d.x, 0.0, d.z};
    auto dg = [&](const glm::dvec3& dD) {
      const glm::dvec3 dd = normalized_derivative(r.D, dD), ddh{dd.x, 0.0, dd.z};
      return ddh * L + dh * (glm::dot(dh, ddh) * K);
    };
    const QuadUv map = quad_uv(s.shapes[2]);
    const glm::dvec3 g = glm::dvec3(r.e.x, 0.0, r.e.z) + dh * L;
    return Jacobian{map.at(g), map.along(dg(r.dDdx)), map.along(dg(r.dDdy))};
  };
  return c;
}

// ---- Finite-difference cases -----------------------------------------------------------------------

// A unit sphere of `kind` at the origin over a textured ground at height `ground_y`; the case is the
// ground's uv after `step` specular events.
FootprintCase sphere_over_ground_case(const char* name, const CameraDesc& cam, MaterialDesc::Kind kind, double ground_y,
                                      int step) {
  FootprintCase c = specular_case(name, cam, kind);
  add_sphere(c.scene, kSpecular, {0, 0, 0}, 1.0);
  ground(c.scene, kDiffuse, glm::translate(glm::dmat4(1.0), {0, ground_y, 0}), 200.0, 1.0);
  c.step = step;
  c.shape = 1;
  return c;
}

// A mirror sphere over a textured ground: the ground as the sphere's lower half reflects it.
FootprintCase mirror_sphere_case() {
  return sphere_over_ground_case("mirror-sphere", pinhole({0, 1.5, 4}, {0, 0, 0}, 35.0), MaterialDesc::Kind::Mirror,
                                 -1.2, 1);
}

// The camera inside a mirror tube: every ray bounces along it; the case is the wall's uv after `bounces`
// reflections (the wall is curved across the axis only: an anisotropic mirror).
FootprintCase mirror_tube_case(int bounces) {
  FootprintCase c;
  c.name = "mirror-tube-" + std::to_string(bounces);
  CameraDesc cam = pinhole({0.3, 0, 0.1}, {0.5, 6, 0}, 60.0);
  cam.up = {0, 0, 1};
  c.scene = base_scene(cam);
  const int mirror = add_material(c.scene, MaterialDesc::Kind::Mirror);
  add_cylinder(c.scene, mirror, 1.0, -1.0, 40.0).uv_scale = {4.0, 41.0};
  c.step = bounces;
  c.shape = 0;
  return c;
}

// A glass sphere (index 1.5) over a textured ground: the ground as seen through it, refracted in and out.
FootprintCase glass_sphere_case() {
  return sphere_over_ground_case("glass-sphere", pinhole({0, 2.5, 3.5}, {0, 0, 0}, 35.0), MaterialDesc::Kind::Glass,
                                 -1.1, 2);
}

std::vector<FootprintCase> all_footprint_cases() {
  std::vector<FootprintCase> out;
  for (double a : kTiltAngles) out.push_back(tilted_plane_case(a));
  out.push_back(sphere_case());
  out.push_back(cylinder_inside_case());
  out.push_back(flat_mirror_case());
  out.push_back(glass_slab_case());
  out.push_back(mirror_sphere_case());
  for (int k = 1; k <= 3; ++k) out.push_back(mirror_tube_case(k));
  out.push_back(glass_sphere_case());
  return out;
}

// ---- Measurement -----------------------------------------------------------------------------------

namespace {

double frobenius(const glm::dvec2& a, const glm::dvec2& b) { return std::sqrt(glm::dot(a, a) + glm::dot(b, b)); }

// |J_m J_m^T - J_t J_t^T| / |J_t J_t^T| (Frobenius); J J^T = dx dx^T + dy dy^T.
double ellipse_error(const Footprint& m, const Jacobian& t) {
  auto moments = [](glm::dvec2 a, glm::dvec2 b) {
    return glm::dvec3(a.x * a.x + b.x * b.x, a.x * a.y + b.x * b.y, a.y * a.y + b.y * b.y);
  };
  const glm::dvec3 mm = moments(m.dx, m.dy), mt = moments(t.dx, t.dy), d = mm - mt;
  auto norm = [](glm::dvec3 v) { return std::sqrt(v.x * v.x + 2.0 * v.y * v.y + v.z * v.z); };
  return norm(d) / norm(mt);
}

// Nearest-rank percentile of |v|.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  const size_t rank = size_t(std::ceil(p * double(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

double signed_median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];
}

}  // namespace

CaseResult measure_case(const FootprintCase& c, int resolution) {
  CaseResult out;
  out.name = c.name;
  EmbreeScene geometry(c.scene);
  // The closed forms are written for kCaseResolution; other sizes only with finite differences.
  const int res = c.closed_form ? kCaseResolution : resolution;
  FootprintChainTracer tracer(c.scene, geometry, res, res);
  std::array<std::vector<double>, kFootprintMethods> j_err, e_err;
  for (int py = 0; py < res; ++py) {
    for (int px = 0; px < res; ++px) {
      const double x = px + 0.5, y = py + 0.5;
      const auto chain = tracer.walk(x, y);
      if (int(chain.size()) <= c.step || chain[size_t(c.step)].hit.shape != c.shape) continue;
      ++out.pixels;
      const ChainStep& step = chain[size_t(c.step)];
      Jacobian truth;
      if (c.closed_form) {
        auto cf = c.closed_form(x, y);
        if (!cf) {
          ++out.rejected;
          continue;
        }
        truth = *cf;
        glm::dvec2 d = truth.uv - step.hit.uv;
        const ShapeDesc& shape = c.scene.shapes[size_t(c.shape)];
        if (shape.kind != ShapeDesc::Kind::Quad) d.x -= shape.uv_scale.x * std::round(d.x / shape.uv_scale.x);
        out.uv_mismatch = std::max(out.uv_mismatch, glm::length(d));
      } else {
        const FdJacobian fd = tracer.finite_difference(chain, x, y, kFdStep)[size_t(c.step)];
        if (!fd.valid || !(fd.error_estimate <= kFdConverged * frobenius(fd.dx, fd.dy))) {
          ++out.rejected;
          continue;
        }
        truth = {step.hit.uv, fd.dx, fd.dy};
      }
      const double norm = frobenius(truth.dx, truth.dy);
      const double level = chosen_level(truth.dx, truth.dy), minor = minor_level(truth.dx, truth.dy);
      for (int i = 0; i < kFootprintMethods; ++i) {
        const Footprint& fp = step.footprint[size_t(i)];
        j_err[size_t(i)].push_back(frobenius(fp.dx - truth.dx, fp.dy - truth.dy) / norm);
        e_err[size_t(i)].push_back(ellipse_error(fp, truth));
        out.level_error[size_t(i)].push_back(chosen_level(fp.dx, fp.dy) - level);
        out.minor_error[size_t(i)].push_back(minor_level(fp.dx, fp.dy) - minor);
      }
    }
  }
  for (int i = 0; i < kFootprintMethods; ++i) {
    ErrorStats& s = out.method[size_t(i)];
    const auto& j = j_err[size_t(i)];
    const auto& l = out.level_error[size_t(i)];
    s.j_median = percentile(j, 0.5);
    s.j_p99 = percentile(j, 0.99);
    s.j_max = percentile(j, 1.0);
    s.level_median = percentile(l, 0.5);
    s.level_p99 = percentile(l, 0.99);
    s.level_max = percentile(l, 1.0);
    s.level_signed_median = signed_median(l);
    s.ellipse_median = percentile(e_err[size_t(i)], 0.5);
    s.ellipse_p99 = percentile(e_err[size_t(i)], 0.99);
    s.minor_median = percentile(out.minor_error[size_t(i)], 0.5);
    s.minor_p99 = percentile(out.minor_error[size_t(i)], 0.99);
  }
  return out;
}

}  // namespace tt::test
