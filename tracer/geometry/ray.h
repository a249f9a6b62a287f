#pragma once
// A ray and its differentials (Igehy 1999, "Tracing Ray Differentials").
//
// A ray is a function of the film position (x, y) in pixels: R(x, y) = { o(x, y), d(x, y) } with d of
// unit length. Its differentials are the partial derivatives of origin and direction with respect to x
// and y, kept as derivatives (not as offset rays) so every transfer, reflection and refraction is the
// chain rule applied to a formula, and so a derivative can be checked against a central difference.
//
// Because d is normalised, dd/dx is perpendicular to d: for an unnormalised direction D,
//     d = D / |D|,   dd/dx = (dD/dx (D.D) - D (D.dD/dx)) / |D|^3.
//
// `has_differentials` is false once a differential became invalid (a grazing transfer, an overflow, a
// non-finite value); from then on the ray carries none and every footprint it makes is the documented
// fallback (see surface_hit.h). It never turns back on.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace tt {

struct Ray {
  glm::dvec3 o{0.0};
  glm::dvec3 d{0.0, 0.0, -1.0};  // unit length
  double tmin = 0.0;
  double tmax = 1e300;
};

struct RayDifferential {
  Ray ray;
  bool has_differentials = false;
  glm::dvec3 dodx{0.0}, dody{0.0};  // d origin / d pixel
  glm::dvec3 dddx{0.0}, dddy{0.0};  // d direction / d pixel (perpendicular to ray.d)

  // Multiplies every differential by s: the footprint of one of spp samples (see camera.h).
  void scale_differentials(double s) {
    dodx *= s;
    dody *= s;
    dddx *= s;
    dddy *= s;
  }
};

// Whether every component of v is finite.
inline bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Derivative of D / |D| given the derivative dD of the unnormalised vector D.
inline glm::dvec3 normalized_derivative(const glm::dvec3& D, const glm::dvec3& dD) {
  const double dd = glm::dot(D, D);
  const double len = std::sqrt(dd);
  const double inv = 1.0 / (dd * len);  // one division for the three components
  return (dD * dd - D * glm::dot(D, dD)) * inv;
}

}  // namespace tt
