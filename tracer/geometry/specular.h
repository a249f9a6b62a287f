#pragma once
// Perfect specular reflection and refraction of a ray and of its differentials (Igehy 1999, section 3).
//
// Conventions: d is the unit incident direction, n the unit shading normal turned to face the incident
// side (d . n < 0), and dn/dx its derivative with the same orientation; dp/dx is the hit's transferred
// differential (surface_hit.h). The new ray starts at the hit point p, so its origin derivative is dp/dx.
//
// Reflection.  r = d - 2 (d . n) n.  By the product rule, with (d.n)' = dd/dx . n + d . dn/dx:
//     dr/dx = dd/dx - 2 [ (d . n) dn/dx + (d.n)' n ].
//
// Refraction (derived here; eta = n_i / n_t, the index on the incident side over the transmitted side).
// Snell's law in vector form: the transmitted direction keeps eta times the tangential part of d and
// gets the normal part that makes it unit:
//     c_i = -d . n  (> 0),     c_t = sqrt(1 - eta^2 (1 - c_i^2))   (imaginary: total internal reflection)
//     t = eta d + mu n,        mu = eta c_i - c_t.
// (Check: |t|^2 = eta^2 - 2 eta mu c_i + mu^2 = eta^2 - (eta^2 c_i^2 - c_t^2) = 1.)
// Differentiating, eta being constant:
//     dt/dx  = eta dd/dx + mu dn/dx + (dmu/dx) n
//     dmu/dx = eta dc_i/dx - dc_t/dx,            dc_i/dx = -(dd/dx . n + d . dn/dx)
//     c_t^2 = 1 - eta^2 + eta^2 c_i^2   =>   2 c_t dc_t/dx = 2 eta^2 c_i dc_i/dx
//     =>  dmu/dx = (eta - eta^2 c_i / c_t) dc_i/dx.
// Every eta here is n_i / n_t, the same ratio that scales d in t = eta d + mu n. Igehy writes the same
// result with his own sign convention for d . n; an implementation that takes eta as n_t / n_i (the
// other common convention) must use 1/eta in every one of these places, including the eta^2 c_i / c_t
// term, which is the slip suspected in pbrt-v4's version. tests/tracer/geometry/specular_differentials_test.cpp
// checks this formula against central differences of real neighbouring refracted rays.
//
// Invalid input (the incoming ray or hit carries no differentials) or a result that is not finite, or a
// refraction within kGrazingCos of the critical angle (c_t -> 0 makes dc_t/dx blow up), gives a ray
// without differentials (the fallback of surface_hit.h).
#include <optional>

#include "tracer/geometry/ray.h"
#include "tracer/geometry/surface_hit.h"

namespace tt {

// Fresnel reflectance of a smooth dielectric for unpolarised light, cos_i > 0 on the incident side,
// eta = n_i / n_t. 1 under total internal reflection.
double fresnel_dielectric(double cos_i, double eta);

// The shading normal and its derivatives turned to face the incoming ray.
struct FacingNormal {
  glm::dvec3 n, dndx, dndy;
  bool flipped;  // true when the ray arrived on the inside (d . ns > 0)
};
FacingNormal facing_normal(const glm::dvec3& d, const SurfaceHit& hit, const HitDifferentials& diff);

// The mirrored ray from the hit, with tmin as given.
RayDifferential reflect_ray(const RayDifferential& in, const SurfaceHit& hit, const HitDifferentials& diff,
                            double tmin);

// The refracted ray for eta = n_i / n_t, or nothing under total internal reflection.
std::optional<RayDifferential> refract_ray(const RayDifferential& in, const SurfaceHit& hit,
                                           const HitDifferentials& diff, double eta, double tmin);

}  // namespace tt
