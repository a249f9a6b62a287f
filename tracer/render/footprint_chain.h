#pragma once
// The footprint chain of one film position: the specular path of its camera ray, hit by hit, with the
// footprint every method (ray differentials, isotropic and anisotropic ray cones) gives at each hit, and
// the ground-truth Jacobian from real neighbouring rays.
//
// The path. Mirrors reflect; glass refracts (reflects under total internal reflection): the branch whose
// footprint reaches the surfaces seen through the glass. The walk stops at a diffuse hit, a miss, or after
// max_depth specular events (the integrator's limit). The walk propagates the differentials and the cone
// exactly as the integrator does (specular.h, ray_cone.h) and asks Integrator::footprint_at for each
// method's footprint, so what is reported is what the renderer uses.
//
// The finite-difference Jacobian. A film position x + h traced through the *same sequence of events*
// (reflect or refract at each step, the same shape hit at each step) gives uv_k(x + h) at step k; the
// central difference (uv_k(x + h) - uv_k(x - h)) / 2h is d uv_k / dx with truncation error
// h^2 / 6 |uv_k'''| (Taylor). Richardson's rule estimates it from a second difference at 2h:
// |D(2h) - D(h)| / 3, reported so a caller can see when the difference is not converged (a silhouette, a
// seam or a pole inside the stencil). A neighbour that leaves the path (another shape, a miss, total
// internal reflection where the centre refracted) makes the step's difference unavailable. u on spheres
// and cylinders is periodic (uv_scale.x per turn): differences are taken modulo the period, so the seam at
// phi = 0 does not make a jump.
//
// Units: the chain's differentials and cone are scaled for spp like the renderer's (camera.h), and so is
// the finite-difference Jacobian (it is multiplied by the same scale): every J is per sample.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "texture/core/footprint.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/render/integrator.h"
#include "tracer/footprint/ray_cone.h"
#include "tracer/scene/scene_description.h"

namespace tt {

inline constexpr int kFootprintMethods = 3;
inline constexpr std::array<FootprintMethod, kFootprintMethods> kAllFootprintMethods = {
    FootprintMethod::Differentials, FootprintMethod::Cones, FootprintMethod::ConesAniso};

enum class SpecularEvent { None, Reflect, Refract };

struct ChainStep {
  SurfaceHit hit;
  RayDifferential ray;                                 // the ray arriving at the hit
  RayCone cone;                                        // its cone
  std::array<Footprint, kFootprintMethods> footprint;  // indexed like kAllFootprintMethods
  SpecularEvent leave = SpecularEvent::None;           // how the path goes on (None: it ends here)
};

// The 2x2 Jacobian of one step by central differences and Richardson's estimate of its truncation error.
struct FdJacobian {
  bool valid = false;
  glm::dvec2 dx{0.0}, dy{0.0};  // d uv / dx, d uv / dy per sample
  double error_estimate = 0.0;  // |D(2h) - D(h)| / 3 over both columns (Frobenius), same units
};

class FootprintChainTracer {
 public:
  // `scene` and `geometry` outlive the tracer. width x height is the film, spp scales the footprints.
  FootprintChainTracer(const SceneDescription& scene, const EmbreeScene& geometry, int width, int height, int spp = 1);

  // The path through film position (x, y) (pixels, e.g. 10.5 for the centre of pixel 10).
  std::vector<ChainStep> walk(double x, double y) const;

  // d uv / d(x, y) at every step of `chain` (the walk from (x, y)) from neighbours at +-h and +-2h pixels.
  std::vector<FdJacobian> finite_difference(const std::vector<ChainStep>& chain, double x, double y, double h) const;

  const Camera& camera() const { return camera_; }
  double footprint_scale() const { return scale_; }

 private:
  // The uv of each step of the path from (x, y) forced to follow `chain`'s events and shapes; shorter
  // than the chain when the path leaves it.
  std::vector<glm::dvec2> follow(const std::vector<ChainStep>& chain, double x, double y) const;
  double u_period(int shape) const;

  const SceneDescription& scene_;
  const EmbreeScene& geometry_;
  Camera camera_;
  double scale_;
  RayCone cone_;
  std::vector<std::unique_ptr<SurfaceTexture>> no_textures_;  // footprint_at reads none
  std::vector<Integrator> methods_;                           // indexed like kAllFootprintMethods
};

}  // namespace tt
