#pragma once
// The footprint-accuracy cases: small scenes whose footprint has a ground truth, and the measurement of
// every footprint method against it over the pixels of a small image.
//
// A case names one hit of the specular path (`step`: 0 is the camera ray's first hit) on one shape, and
// the truth of the uv Jacobian J there, either
//  - a closed form: the hit point solved analytically for the pinhole camera's ray (camera.h's model,
//    rewritten here), differentiated by hand and mapped through the shape's uv (see the .cpp), or
//  - finite differences of real rays (FootprintChainTracer::finite_difference), for paths through curved
//    mirrors and glass where no closed form is practical.
// A pixel counts when its path reaches the step on the case's shape. Its truth is rejected (and counted)
// when the closed form has none there or the finite difference is not converged: Richardson's estimate of
// its truncation error above kFdConverged of |J| (a seam, a pole or a silhouette inside the stencil).
//
// Errors per pixel and method: the relative Frobenius error |J_m - J_t| / |J_t|, and the level error
// level(J_m) - level(J_t), the level being the mip level a trilinear lookup reads: lod.h's lod for a
// kTextureSize^2 texture, clamped to [0, log2 kTextureSize]. Medians and 99th percentiles of their
// absolute values summarise the image. J's columns are the footprint in the pixel's x and y; a cone's are
// its ellipse axes, so the cones' J error includes a change of basis (about sqrt 2 for axes turned 45
// degrees or swapped) that no filter sees: every filter reads the pre-image parallelogram or ellipse,
// whose shape is M = J J^T. The ellipse error |M_m - M_t| / |M_t| compares that. The minor level is the
// level an anisotropic filter reads: log2 of the minor axis in texels, lod - log2(aniso) with
// footprint_info's lod and anisotropy (surface_texture.h), clamped like the level.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tracer/render/footprint_chain.h"
#include "tracer/scene/scene_description.h"

namespace tt::test {

// Indices into kAllFootprintMethods (footprint_chain.h).
inline constexpr size_t kDiff = 0, kCone = 1, kAniso = 2;

inline constexpr int kTextureSize = 512;
inline constexpr int kCaseResolution = 32;
// Richardson's estimate of a finite difference's truncation error, relative to |J|, below which the
// difference is taken as the truth (the tolerances on differentials are 10x above it).
inline constexpr double kFdConverged = 1e-7;
// Film step of the central differences, pixels. Truncation is h^2 / 6 |uv'''| ~ h^2 / (6 L^2) |uv'| with
// L the number of pixels over which J changes by its own size. L is ~10 px on most of these 32 px films
// but ~1 px near a convex mirror's silhouette (the reflected direction turns ~0.16 rad per pixel on the
// mirror sphere), where h = 1e-3 was measured to leave half the pixels unconverged. h = 1e-4 gives
// h^2 / 6 ~ 2e-9 relative at L = 1; rounding of the double-precision hits (~1e-15 of the uv, up to ~1e2
// on the ground planes) adds ~1e-13 / (2 h |J|) ~ 5e-9 relative for |J| ~ 1e-1. Both are below
// kFdConverged, which Richardson's estimate checks per pixel.
inline constexpr double kFdStep = 1e-4;

struct Jacobian {
  glm::dvec2 uv{0.0};
  glm::dvec2 dx{0.0}, dy{0.0};
};

struct FootprintCase {
  std::string name;
  SceneDescription scene;
  int step = 0;
  int shape = 0;
  // The closed-form truth at film position (x, y); nullopt where it has none. Empty: finite differences.
  std::function<std::optional<Jacobian>(double x, double y)> closed_form;
};

struct ErrorStats {
  double j_median = 0, j_p99 = 0, j_max = 0;
  double level_median = 0, level_p99 = 0, level_max = 0;
  double level_signed_median = 0;  // positive: the method picks a blurrier level than the truth
  double ellipse_median = 0, ellipse_p99 = 0;
  double minor_median = 0, minor_p99 = 0;
};

struct CaseResult {
  std::string name;
  int pixels = 0;            // pixels whose path reaches the case's hit
  int rejected = 0;          // of those, pixels without a converged truth (left out of the statistics)
  double uv_mismatch = 0.0;  // closed form only: largest |uv_closed_form - uv_traced| (same point?)
  std::array<ErrorStats, kFootprintMethods> method;                // indexed like kAllFootprintMethods
  std::array<std::vector<double>, kFootprintMethods> level_error;  // signed, per measured pixel
  std::array<std::vector<double>, kFootprintMethods> minor_error;  // signed, per measured pixel
};

// The level a trilinear lookup reads for a footprint (see above).
double chosen_level(const glm::dvec2& dx, const glm::dvec2& dy);
// The level an anisotropic lookup reads (the minor axis, see above).
double minor_level(const glm::dvec2& dx, const glm::dvec2& dy);

CaseResult measure_case(const FootprintCase& c, int resolution = kCaseResolution);

// The closed-form cases: a plane facing the camera, "tilted-<deg>" planes at kTiltAngles, a sphere, the
// inside of a cylinder, a plane in a flat mirror, a plane under a glass slab.
inline constexpr std::array<double, 7> kTiltAngles = {0, 15, 30, 45, 60, 75, 85};
FootprintCase facing_plane_case();
FootprintCase tilted_plane_case(double degrees);
FootprintCase sphere_case();
FootprintCase cylinder_inside_case();
FootprintCase flat_mirror_case();
FootprintCase glass_slab_case();

// The finite-difference cases: a ground plane in a mirror sphere, the wall of a mirror tube after 1, 2 or
// 3 bounces, a ground plane through a glass sphere (in and out).
FootprintCase mirror_sphere_case();
FootprintCase mirror_tube_case(int bounces);
FootprintCase glass_sphere_case();

// Every case above, closed forms first.
std::vector<FootprintCase> all_footprint_cases();

}  // namespace tt::test
