#pragma once
// Ray cones (Akenine-Möller et al., Ray Tracing Gems 2019 ch. 20; JCGT 10(1) 2021; refraction after Ray
// Tracing Gems II ch. 10): the cheap alternative to ray differentials. A ray carries one cone, a width w
// (the cone's full diameter at the ray origin, for one pixel step) and a full spread angle gamma, both
// signed (a converging cone has gamma < 0; its width shrinks through 0 and grows again, |w| is used).
//
// Along a segment of length t the width grows as w(t) = w + 2 t tan(gamma / 2): the half angle, as the
// JCGT paper's errata corrects (its printed w = 2 t tan(alpha) doubles the cone).
//
// Camera. One pixel at the image centre spans 2 h / H at unit distance (h = tan(fov / 2), H the film
// height in pixels), so the pixel's full spread angle is gamma0 = 2 atan(h / H) with w0 = 0 at the eye.
// An orthographic camera has gamma0 = 0 and w0 = 2 h / H (h the half view height). A thin lens uses the
// pinhole cone (the lens sample is fixed across a pixel step, as for the differentials). The spp scale of
// camera.h multiplies both.
//
// Curvature. The shape operator S (dn = S dp on the tangent plane) from the hit's dn/du, dn/dv and dp/du,
// dp/dv: with P = [dp/du dp/dv] and G = P^T P, B = P^T [dn/du dn/dv], the mean curvature is
// H = tr(G^-1 B) / 2, positive when the normal spreads away from the surface (a sphere seen from outside
// has H = 1/r). It is measured for the normal that faces the incoming ray, so a concave mirror has H < 0.
//
// Reflection. Across the cone's width the normal turns by H w, and a mirror turns the reflected direction
// by twice the normal's turn: gamma' = gamma + 2 H w, width unchanged at the hit.
//
// Refraction (derived here). With eta = n_i / n_t, c_i = cos(theta_i), c_t = cos(theta_t), Snell's law
// sin(theta_t) = eta sin(theta_i) differentiated in the plane of incidence gives d theta_t = eta (c_i / c_t)
// d theta_i: an incoming spread gamma leaves as eta (c_i / c_t) gamma. A normal turned by delta changes
// theta_i by delta and the refracted direction, measured in the fixed frame, by (eta c_i / c_t - 1) delta.
// So gamma' = k gamma + (k - 1) H w with k = eta c_i / c_t, width unchanged at the hit. The in-plane factor
// is used for the whole cone because the footprint is longest, and aliasing starts, in that plane (out of
// the plane the factor would be eta). Total internal reflection uses the reflection rule.
//
// Footprint. The cone meets the surface in an ellipse: w across the plane of incidence and w / |cos theta|
// along it. `cones` is the isotropic variant of the 2019 chapter: a disc of diameter w / |cos theta| (the
// ellipse's major axis: lod = log2 of it, which is the chapter's lambda). `cones-aniso` (JCGT 2021) gives
// the filter the ellipse itself: J's columns are the uv images of (w / |cos theta|) t1 and w t2, with t1 the
// ray direction projected on the tangent plane and t2 = n x t1. Either way the uv images use the same least
// squares on dp/du, dp/dv as the differentials (surface_hit.h).
#include "texture/core/footprint.h"
#include "tracer/scene/scene_description.h"
#include "tracer/geometry/surface_hit.h"

namespace tt {

enum class FootprintMethod { Differentials, Cones, ConesAniso };

// "differentials" | "cones" | "cones-aniso"
bool parse_footprint_method(const std::string& name, FootprintMethod* out);
std::string footprint_method_name(FootprintMethod m);

struct RayCone {
  double width = 0.0;   // full diameter at the ray origin, per pixel step
  double spread = 0.0;  // full spread angle, radians
};

RayCone camera_ray_cone(const CameraDesc& cam, int film_height);

// The cone's width after travelling t along its ray.
inline double cone_width_at(const RayCone& c, double t) { return c.width + 2.0 * t * std::tan(0.5 * c.spread); }

// Mean curvature at the hit for the normal facing direction -d (see above); 0 where it cannot be measured.
double mean_curvature(const SurfaceHit& hit, const glm::dvec3& d);

// The cones leaving the hit (width at the hit = the incoming cone's width there).
RayCone reflect_ray_cone(const RayCone& in, double t_hit, double curvature);
// eta = n_i / n_t; cos_i = |n . d_in| and cos_t = |n . d_t| of the refraction.
RayCone refract_ray_cone(const RayCone& in, double t_hit, double curvature, double eta, double cos_i, double cos_t);

// The footprint of a cone of width `width` (at the hit) arriving along d.
Footprint cone_footprint(const SurfaceHit& hit, const glm::dvec3& d, double width, bool anisotropic);

}  // namespace tt
