#pragma once
// The camera: a film position (x, y) in pixels, x right and y down from the top-left corner, and a lens
// sample become a ray with its differentials d/dx and d/dy (see ray.h).
//
// Frame: w = normalize(look_at - eye) (forward), r = normalize(w x up) (right), u = r x w (up on film).
// The film point (x, y) maps to screen coordinates sx = (2x/W - 1) * a * h, sy = (1 - 2y/H) * h, with
// a = W/H and h the half height of the view at unit distance (tan(fov/2)) or in world units (ortho).
//
//  - pinhole:       o = eye,  D = w + sx r + sy u,  d = D/|D|.  do/dx = 0, dD/dx = (2 a h / W) r, dD/dy =
//                   -(2 h / H) u, and dd/dx follows by differentiating the normalisation (ray.h).
//  - thin lens:     a lens point e = eye + R (lx r + ly u) (R the lens radius, (lx, ly) on the unit disc)
//                   and the in-focus point f = eye + F D (F the focus distance, D as for the pinhole, so
//                   f lies on the plane at distance F along w). o = e, d = (f - e)/|f - e|. The lens sample
//                   is held fixed across the pixel step (the derivative is of one sample's ray), so
//                   do/dx = 0 and d(f - e)/dx = F dD/dx.
//  - orthographic:  o = eye + sx r + sy u, d = w. do/dx = (2 a h / W) r, do/dy = -(2 h / H) u, dd = 0.
//
// Per-sample footprint. These derivatives are per pixel step. A box pixel of width 1 covered by spp
// stratified samples gives each sample a stratum of area 1/spp, that is of side 1/sqrt(spp) pixels; a
// sample's footprint should be its stratum (so the spp footprints tile the pixel and filtering is not done
// twice: once by the texture filter, again by averaging the samples). The renderer therefore scales the
// differentials by spp_footprint_scale(spp) = max(1/8, 1/sqrt(spp)). The floor at 1/8 (64 spp) keeps
// filters from being asked for footprints far below a texel when the pixel average is already a good
// low-pass; it is the same floor pbrt uses.
#include "tracer/geometry/ray.h"
#include "tracer/packets/ray_lanes.h"
#include "tracer/scene/scene_description.h"

namespace tt {

double spp_footprint_scale(int spp);

class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);

  // The ray through film point (x, y) (pixels) with lens sample (lx, ly) in [0, 1)^2 (ignored without
  // an aperture). Differentials are per pixel step, unscaled.
  RayDifferential generate(double x, double y, double lx = 0.5, double ly = 0.5) const;
  // generate(x[i], y[i], lx[i], ly[i]) with its differentials scaled by `scale`, for i < n <= kLanes,
  // into `out`: the pinhole camera in arrays (the same operations, so the same bits), the others ray by
  // ray.
  void generate_lanes(const double* x, const double* y, const double* lx, const double* ly, int n, double scale,
                      RayLanes& out) const;

  bool has_lens() const { return lens_radius_ > 0.0 && type_ == CameraDesc::Type::Perspective; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  CameraDesc::Type type_;
  glm::dvec3 eye_, forward_, right_, up_;
  double half_h_ = 1.0;  // tan(fov/2) or ortho_height / 2
  double aspect_ = 1.0;
  double two_over_w_ = 1.0, two_over_h_ = 1.0;  // 2 / width, 2 / height: the film-to-screen scale
  double lens_radius_ = 0.0;
  double focus_ = 1.0;
  int width_, height_;
  glm::dvec3 dsdx_{0.0}, dsdy_{0.0};  // d(sx r + sy u) / dx and / dy: fixed per camera, needed per ray
};

}  // namespace tt
