#pragma once
// `reference`: ground truth for one lookup. The footprint's parallelogram uv + s * dx + t * dy,
// s, t in [-1/2, 1/2] (the pre-image of a box pixel), integrated over level 0 with bilinear
// reconstruction, by an n x n stratified grid at the cell centres (n = ceil(sqrt(reference_samples))).
// Deterministic: no random numbers, the same footprint always gives the same bits.
//
// The midpoint rule on a bilinear (C0, piecewise-smooth) integrand converges as O(1/n^2) for smooth
// regions and O(1/n) per texel edge crossed, so with the default 32 x 32 grid a footprint spanning k
// texels per axis is integrated to about k / 32 of a texel's contrast at worst: it is a reference for
// footprints up to a few texels per sample, which is what the comparisons in docs/filters.md use.
//
// Degenerate footprints: NaN or infinite J give the texture's mean (the limit of the box average over an
// unbounded region of a tiled texture, and what every pyramid filter returns there); J = 0 gives one
// bilinear sample.
#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

class ReferenceFilter final : public TextureFilter {
 public:
  ReferenceFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "reference";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return tex_->base().bytes(); }

 private:
  TexturePtr tex_;
  WrapMode wrap_;
  int n_;  // samples per parallelogram axis
  Texel mean_;
};

}  // namespace tt
