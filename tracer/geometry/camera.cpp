#include "tracer/geometry/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "texture/core/error.h"
#include "tracer/packets/lane_kernels.h"

namespace tt {

double spp_footprint_scale(int spp) { return std::max(1.0 / 8.0, 1.0 / std::sqrt(double(std::max(spp, 1)))); }

Camera::Camera(const CameraDesc& desc, int width, int height)
    : type_(desc.type), eye_(desc.eye), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    std::ostringstream m;
    m << "camera: film size " << width << "x" << height << " must be positive";
    throw Error(m.str());
  }
  glm::dvec3 view = desc.look_at - desc.eye;
  glm::dvec3 right = glm::cross(view, desc.up);
  if (!(glm::length(view) > 0.0) || !(glm::length(right) > 1e-12 * glm::length(view) * glm::length(desc.up))) {
    throw Error("camera: eye, look_at and up must give a view direction not parallel to up");
  }
  forward_ = glm::normalize(view);
  right_ = glm::normalize(right);
  up_ = glm::cross(right_, forward_);
  aspect_ = double(width) / double(height);
  if (type_ == CameraDesc::Type::Perspective) {
    if (!(desc.fov_deg > 0.0 && desc.fov_deg < 180.0)) {
      std::ostringstream m;
      m << "camera: fov " << desc.fov_deg << " degrees must lie in (0, 180)";
      throw Error(m.str());
    }
    half_h_ = std::tan(0.5 * desc.fov_deg * std::numbers::pi / 180.0);
    lens_radius_ = std::max(desc.aperture, 0.0);
    focus_ = desc.focus_distance > 0.0 ? desc.focus_distance : glm::length(view);
  } else {
    half_h_ = 0.5 * desc.ortho_height;
  }
  two_over_w_ = 2.0 / width_;
  two_over_h_ = 2.0 / height_;
  dsdx_ = right_ * (2.0 * aspect_ * half_h_ / width_);
  dsdy_ = up_ * (-2.0 * half_h_ / height_);
}

RayDifferential Camera::generate(double x, double y, double lx, double ly) const {
  const double sx = (x * two_over_w_ - 1.0) * aspect_ * half_h_;
  const double sy = (1.0 - y * two_over_h_) * half_h_;
  const glm::dvec3& dsdx = dsdx_;
  const glm::dvec3& dsdy = dsdy_;
  RayDifferential rd;
  rd.has_differentials = true;
  if (type_ == CameraDesc::Type::Orthographic) {
    rd.ray.o = eye_ + sx * right_ + sy * up_;
    rd.ray.d = forward_;
    rd.dodx = dsdx;
    rd.dody = dsdy;
    return rd;
  }
  const glm::dvec3 D = forward_ + sx * right_ + sy * up_;
  if (lens_radius_ <= 0.0) {
    rd.ray.o = eye_;
    rd.ray.d = glm::normalize(D);
    rd.dddx = normalized_derivative(D, dsdx);
    rd.dddy = normalized_derivative(D, dsdy);
    return rd;
  }
  // Concentric map of the square sample onto the unit disc (Shirley and Chiu 1997): area preserving
  // and continuous, so stratified lens samples stay stratified.
  double a = 2.0 * lx - 1.0, b = 2.0 * ly - 1.0, r = 0.0, phi = 0.0;
  if (a != 0.0 || b != 0.0) {
    if (std::abs(a) > std::abs(b)) {
      r = a;
      phi = (std::numbers::pi / 4.0) * (b / a);
    } else {
      r = b;
      phi = std::numbers::pi / 2.0 - (std::numbers::pi / 4.0) * (a / b);
    }
  }
  const glm::dvec3 e = eye_ + lens_radius_ * r * (std::cos(phi) * right_ + std::sin(phi) * up_);
  const glm::dvec3 toward = eye_ + focus_ * D - e;
  rd.ray.o = e;
  rd.ray.d = glm::normalize(toward);
  rd.dddx = normalized_derivative(toward, focus_ * dsdx);
  rd.dddy = normalized_derivative(toward, focus_ * dsdy);
  return rd;
}

void Camera::generate_lanes(const double* x, const double* y, const double* lx, const double* ly, int n, double scale,
                            RayLanes& out) const {
  if (type_ != CameraDesc::Type::Perspective || lens_radius_ > 0.0) {
    for (int i = 0; i < n; ++i) {
      RayDifferential r = generate(x[i], y[i], lx[i], ly[i]);
      r.scale_differentials(scale);
      out.set(i, r);
    }
    return;
  }
  // The pinhole branch of generate() in arrays (lane_kernels.h); lanes past n repeat lane 0.
  lanes::Pinhole c{two_over_w_, two_over_h_, aspect_, half_h_, {}, {}, {}, {}, {}, {}};
  for (int k = 0; k < 3; ++k) {
    c.eye[k] = eye_[k];
    c.forward[k] = forward_[k];
    c.right[k] = right_[k];
    c.up[k] = up_[k];
    c.dsdx[k] = dsdx_[k];
    c.dsdy[k] = dsdy_[k];
  }
  alignas(64) double px[kLanes], py[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    px[i] = x[i < n ? i : 0];
    py[i] = y[i < n ? i : 0];
  }
  lanes::kernels().pinhole(c, px, py, scale, out);
}

}  // namespace tt
