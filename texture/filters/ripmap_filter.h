#pragma once
// `ripmap`: per-axis level selection in a rip-map (texture/prefilter/ripmap.h).
//
// The footprint's axis-aligned extents in level-0 texels are those of the bounding box of the
// parallelogram uv +- J/2: e_u = (|du/dx| + |du/dy|) W, e_v = (|dv/dx| + |dv/dy|) H. Each gives a
// continuous level, lod_u = log2(e_u), lod_v = log2(e_v), blended between its two neighbouring levels as
// in lod.h (level 0 below 1 texel, the coarsest beyond). The result is bilinear in the four images
// (u fine/coarse x v fine/coarse) weighted by the product of the two blends; `lookup --json` reports them
// as [i, j, weight]. NaN or infinite J read the 1 x 1 image (the texture's average).
//
// Axis-aligned footprints are filtered without over-blur; an oblique one is filtered over its bounding
// box, which for a 45 degree needle of length L is L/sqrt(2) on both axes: the rip-map's over-blur,
// measured against ewa in docs/filters.md.
#include <memory>

#include "texture/filters/filter.h"
#include "texture/prefilter/ripmap.h"
#include "texture/prefilter/texture.h"

namespace tt {

class RipMapFilter final : public TextureFilter {
 public:
  RipMapFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "ripmap";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return ripmap_->bytes(); }

 private:
  TexturePtr tex_;
  WrapMode wrap_;
  std::unique_ptr<RipMap> ripmap_;
};

}  // namespace tt
