#pragma once
// The procedural checkerboard: a texture whose exact box-filtered value has a closed form, so it serves
// as the oracle that footprint filters are measured against.
//
// With `checks` squares per uv unit, cell (i, j) = (floor(u * checks), floor(v * checks)) has colour
// `a` when i + j is even and `b` when it is odd; so the cell holding uv = (0, 0)+ is `a`.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "texture/core/footprint.h"

namespace tt {

// The 1D square wave s(x) = +1 on [2k, 2k + 1), -1 on [2k + 1, 2k + 2), its integral from 0, and its mean
// over [x0, x1]. x is in check units (u * checks).
double square_wave(double x);
double square_wave_integral(double x);
double square_wave_mean(double x0, double x1);

class Checkerboard {
 public:
  Checkerboard(int checks, glm::dvec3 a, glm::dvec3 b) : checks_(checks), a_(a), b_(b) {}

  int checks() const { return checks_; }
  glm::dvec3 color_a() const { return a_; }
  glm::dvec3 color_b() const { return b_; }

  // The colour at one point.
  glm::dvec3 value(glm::dvec2 uv) const;

  // The exact mean colour over the axis-aligned box [lo, hi] (either corner order).
  glm::dvec3 box_mean(glm::dvec2 lo, glm::dvec2 hi) const;

  // The exact mean over the axis-aligned bounding box of the footprint's parallelogram
  // uv + s dx + t dy, s, t in [-1/2, 1/2]. A zero footprint gives the point value; a NaN or infinite one
  // (a grazing or missed differential) gives the mean of the two colours, the limit of ever larger boxes.
  // A NaN uv reads as uv = 0 so the result is always finite.
  glm::dvec3 box_filtered(const Footprint& fp) const;

 private:
  int checks_;
  glm::dvec3 a_, b_;
};

}  // namespace tt
