#pragma once
// The filter interface: one footprint in, one linear RGBA colour out.
//
// A filter is made for one texture with its options (FilterOptions plays the part of OIIO's TextureOpt)
// and is immutable afterwards, so one filter serves any number of threads. `lookup` may fill a
// LookupStats with what it did: the continuous level it chose, the levels it read with their weights, and
// the texels it read. Passing nullptr costs one predictable branch per texel group.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include "texture/core/footprint.h"
#include "texture/image/image.h"
#include "texture/prefilter/mip_filter.h"
#include "texture/core/wrap.h"

namespace tt {

struct FilterOptions {
  WrapMode wrap;
  MipFilter mip_filter = MipFilter::Box;  // the low-pass filter the pyramid (and rip-map) is built with
  int max_aniso = 16;         // anisotropic filters: the longest major/minor ratio honoured
  double ewa_alpha = 2.0;     // EWA: Gaussian falloff exp(-alpha * r^2) on the unit ellipse
  double ewa_radius = 1.0;    // EWA: the unit ellipse's semi-axes, in pixel steps (footprint axes)
  int ewa_max_texels = 4096;  // EWA: most texels one level of one lookup may read (else a coarser level)
  int reference_samples = 1024;  // reference: samples over the footprint's parallelogram
  TexelLayout texel_layout = TexelLayout::RowMajor;  // pyramid and rip-map levels (texture/core/texel_layout.h)
  // Storage of pyramid and rip-map levels (texture/core/texel_format.h). Filters that read the base texture
  // (point, bilinear), the summed-area tables (sat, sat-tent) or OIIO's cache keep float32.
  TexelFormat texel_format = TexelFormat::Float32;
};

// One level read by a lookup. For a rip-map, `level` is the u index and `level_v` the v index.
struct LevelWeight {
  int level = 0;
  int level_v = -1;  // -1: a pyramid level, not a rip-map image
  double weight = 0.0;
};

struct LookupStats {
  double lod = std::numeric_limits<double>::quiet_NaN();  // NaN: the filter has no level
  std::vector<LevelWeight> levels;
  long long texels = 0;
  // Counting mode only (counted_lookup, texture/measure/counted_lookup.h): texel and table-node reads seen by
  // Image::fetch / PrefixTable::node, and the distinct 64-byte cache lines they fall in. -1: not counted.
  long long reads = -1;
  long long cache_lines = -1;

  void add_level(int level, double weight) { levels.push_back({level, -1, weight}); }
};

class TextureFilter {
 public:
  virtual ~TextureFilter() = default;

  virtual Texel lookup(const Footprint& fp, LookupStats* stats = nullptr) const = 0;
  virtual std::string_view name() const = 0;
  // Bytes of the structure the filter reads (the base texture alone, the pyramid, the tables ...).
  virtual size_t bytes() const = 0;
  // Whether every read goes through Image::fetch or PrefixTable::node, so counted_lookup sees it (the
  // OIIO filters read through OIIO's own cache).
  virtual bool counts_reads() const { return true; }
};

}  // namespace tt
