#pragma once
// The film's pixel filter: the weight a point of the image plane has in the pixel it lands in.
//
//   box       every point of the pixel's square counts the same (the default).
//   gaussian  a Gaussian of standard deviation 0.5 pixel around the pixel centre, truncated at 1.5 pixels
//             on each axis (pbrt-v4's default, and Mitsuba's choice of sigma), so a pixel gathers from its
//             neighbours' squares too.
//
// Pixel filters are applied by importance sampling (Ernst, Stamminger, Greiner 2006), not by splatting: a
// pixel's samples are placed with the filter's density, so each one has the same weight and a pixel is
// still a mean of its own samples. The stratified position in [0, 1)^2 is warped axis by axis through the
// inverse of the filter's cumulative distribution (the Gaussian is separable), which keeps the strata:
// a stratum of the unit square maps to a region of equal filter mass. Pixels stay independent, so tiles,
// threads and crops give the same bits.
//
// Why it matters here: `ewa` weights texels with a Gaussian whose screen-space standard deviation is
// sqrt(1 / (2 alpha)) pixel under the local affine map; at alpha = 2 that is 0.5 pixel, the `gaussian`
// pixel filter's. Against a box reference a Gaussian texture filter is penalised for being a different
// pixel filter; against a Gaussian reference it integrates the same thing.
#include <optional>
#include <string_view>

#include <glm/vec2.hpp>

namespace tt {

enum class PixelFilter { Box, Gaussian };

inline constexpr double kGaussianPixelSigma = 0.5;   // pixels
inline constexpr double kGaussianPixelRadius = 1.5;  // pixels from the centre, per axis

std::string_view to_string(PixelFilter f);
std::optional<PixelFilter> parse_pixel_filter(std::string_view name);
inline constexpr const char* kPixelFilterNames = "box, gaussian";

// The truncated Gaussian's inverse distribution on one axis: offset from the centre for u in [0, 1].
double gaussian_pixel_offset(double u);

// Where a sample at stratified position `u` in [0, 1)^2 lands, relative to the pixel's corner: `u` itself
// for the box; for the Gaussian, 0.5 + F^-1(u) per axis with F the truncated Gaussian's distribution, so
// the result lies in [0.5 - radius, 0.5 + radius] and u = (0.5, 0.5) lands on the centre.
// (Inline: the renderer asks per sample, and the box filter's warp is the identity.)
inline glm::dvec2 warp_to_pixel_filter(PixelFilter f, glm::dvec2 u) {
  if (f == PixelFilter::Box) return u;
  return {0.5 + gaussian_pixel_offset(u.x), 0.5 + gaussian_pixel_offset(u.y)};
}

// The `ewa` kernel (texture/filters/ewa_filter.h) a render uses unless told otherwise: for the box, the classic
// alpha = 2 on the pixel-step ellipse (no Gaussian is a box; this one is the filter as published); for the
// Gaussian, the ellipse widened to the filter's 1.5-pixel cut, R = 1.5, with alpha = R^2 / (2 sigma^2) =
// 4.5, so that ewa's screen-space Gaussian is the pixel filter itself, cut at the same 3 sigma.
struct EwaKernel {
  double alpha;
  double radius;
};
EwaKernel ewa_kernel_for(PixelFilter f);

}  // namespace tt
