#pragma once
// FilterOptions: everything a filter is made with besides its texture, in the part OIIO's TextureOpt
// plays. It is the one place each option and its default live: the command line (cli/filter_options_cli.h)
// registers an option per field with these defaults, the scene file sets the film's, and the renderer
// carries the struct whole to every texture it builds.
//
//   wrap               per axis, where taps beyond [0, 1) go: repeat, clamp, mirror, black
//                      (texture/core/wrap.h). A scene texture's own wrap replaces it.
//   mip_filter         the low-pass filter pyramid and rip-map levels are built with
//                      (texture/prefilter/pyramid_kernel.h). A scene texture's own choice replaces it.
//   max_aniso          aniso and ewa: the longest major / minor ratio honoured; beyond it the minor axis
//                      is lengthened (blur) rather than reading more texels.
//   ewa_alpha          ewa: the Gaussian's falloff exp(-alpha r^2) on the unit ellipse.
//   ewa_radius         ewa: the ellipse's semi-axes, in pixel steps along the footprint's axes.
//   ewa_max_texels     ewa: the most texels one level of one lookup may read (else a coarser level).
//   reference_samples  reference: samples over the footprint's parallelogram.
//   texel_layout       pyramid and rip-map levels: row-major or 8 x 8 tiles (texture/core/texel_layout.h);
//                      the same bits either way.
//   texel_format       pyramid and rip-map levels: float32, half or srgb8 (texture/core/texel_format.h).
//                      Filters that read the base texture (point, bilinear), the summed-area tables (sat,
//                      sat-tent) or OIIO's cache keep float32.
// EWA's defaults, alpha 2 and radius 1, are Greene and Heckbert's kernel (texture/filters/ewa_filter.h).
#include "texture/core/texel_format.h"
#include "texture/core/texel_layout.h"
#include "texture/core/wrap.h"
#include "texture/prefilter/pyramid_kernel.h"

namespace tt {

struct FilterOptions {
  WrapMode wrap;
  PyramidKernel mip_filter = PyramidKernel::Box;
  int max_aniso = 16;
  double ewa_alpha = 2.0;
  double ewa_radius = 1.0;
  int ewa_max_texels = 4096;
  int reference_samples = 1024;
  TexelLayout texel_layout = TexelLayout::RowMajor;
  TexelFormat texel_format = TexelFormat::Float32;
};

}  // namespace tt
