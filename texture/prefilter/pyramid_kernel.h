#pragma once
// The low-pass kernels a pyramid (or rip-map) level can be built with: what the user names with
// `--mip-filter` or a scene texture's "mip_filter" (FilterOptions::mip_filter). Not a texture filter:
// these build the levels that the filters of texture/filters then read.
//
// Each is a kernel k(t) in units of the *coarser* level's texel spacing, and a coarse texel's value is
// the integral of k over the finer texels:
//
//     coarse[i] = sum_s fine[s] * (1/r) * integral over texel s of k((x - c_i) / r) dx,
//     r = n / m (fine texels per coarse texel), c_i = (i + 1/2) r,
//
// with x in fine-texel units. Integrating over each fine texel (instead of sampling k at its centre) is
// what makes box and tent exact for any size: their integer translates sum to 1 everywhere, so every fine
// texel's weights add up to m / n and the mean is kept to rounding. Lanczos and Kaiser only nearly form a
// partition of unity, so their weights are renormalised per coarse texel (constants stay exact) and the
// mean is kept to within the bound their tests state.
//
//   box       k = 1 on |t| < 1/2                      the classic 2 x 2 average
//   tent      k = 1 - |t| on |t| < 1                  (a 4-tap [1 3 3 1]/8 filter when halving)
//   lanczos3  k = sinc(t) sinc(t / 3) on |t| < 3
//   kaiser    k = sinc(t) I0(beta sqrt(1 - (t/3)^2)) / I0(beta) on |t| < 3, beta = 4
//
// Taps beyond the edge follow the texture's wrap mode (repeat, mirror, clamp read real texels; black
// reads zero). The sinc-based kernels have negative lobes: their output is clamped to >= 0 in RGB and to
// [0, 1] in alpha, because light and coverage cannot be negative (this is the one place the mean can move,
// by the ringing clipped away).
#include <optional>
#include <string_view>
#include <vector>

#include "texture/core/wrap.h"

namespace tt {

enum class PyramidKernel { Box, Tent, Lanczos3, Kaiser };

std::optional<PyramidKernel> parse_pyramid_kernel(std::string_view name);  // "box" | "tent" | "lanczos3" | "kaiser"
std::string_view to_string(PyramidKernel f);
inline constexpr std::string_view kPyramidKernelNames = "box, tent, lanczos3, kaiser";

// The kernel and its support radius, in coarse-texel units.
double pyramid_kernel(PyramidKernel f, double t);
double pyramid_kernel_radius(PyramidKernel f);

// One fine texel's share of a coarse texel. index is already wrapped into [0, n), or -1 (black: reads 0).
struct ResampleTap {
  int index;
  double weight;
};

// The taps of every coarse texel of an axis resampled from n to m texels (m <= n).
std::vector<std::vector<ResampleTap>> resample_taps(PyramidKernel f, int n, int m, Wrap wrap);

}  // namespace tt
