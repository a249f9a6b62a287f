#pragma once
// `sat`: the box average over the footprint's bounding rectangle from a summed-area table (Crow 1984),
// exact for piecewise-constant texels (texture/prefilter/sat_table.h: integer sums where the values allow it).
//
// The rectangle: the axis-aligned bounding box of the parallelogram uv +- J/2, half-extents
// (|du/dx| + |du/dy|) / 2 and (|dv/dx| + |dv/dy|) / 2 (times W, H for texels). Each half-extent is at
// least 1/2 texel: a one-texel box over piecewise-constant texels is exactly bilinear interpolation, so
// magnification (J -> 0) gives the bilinear filter instead of a division by a zero area; and at most 2^40
// texels, beyond which the box mean changes by less than 1e-12 for any wrap mode. NaN or infinite J give
// the texture's mean. The bounding box of an oblique footprint is larger than the footprint (a 45 degree
// needle's box is its length squared): that is this filter's documented over-blur.
// Level: none (level 0 only, the table is built on it); cost: constant in the footprint's size.
// LookupStats::texels counts the table nodes read (4 per integer box: at most 4 x 3 x 3 = 36 for a
// rectangle inside one period, a few more across wrap boundaries), whatever the rectangle's size.
#include <memory>

#include "texture/filters/filter.h"
#include "texture/prefilter/sat_table.h"
#include "texture/prefilter/texture.h"

namespace tt {

// The footprint's bounding rectangle in level-0 texel units (texel i covers [i, i+1)).
struct TexelRect {
  double cx, cy;  // centre, reduced into one period for repeat (1) and mirror (2)
  double hx, hy;  // half-extents, clamped to [min_half, 2^40]
  bool finite;    // false: J was NaN or infinite (cx, cy still usable)
};
TexelRect footprint_rect(const Footprint& fp, int w, int h, WrapMode wrap, double min_half);

class SatFilter final : public TextureFilter {
 public:
  SatFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "sat";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return table_->bytes(); }
  // The boxes inside the table through the sat kernel (not for Float32 storage, nor Sum64 entries beyond
  // 2^52, which its integer-to-double conversion needs); the rest through lookup.
  std::unique_ptr<const BatchPlan> batch_plan(SimdPath path) const override;
  bool batch_bits_exact() const override { return false; }  // within one float ulp
  const SummedAreaTable& table() const { return *table_; }
  WrapMode wrap() const { return wrap_; }

 private:
  TexturePtr tex_;
  WrapMode wrap_;
  std::unique_ptr<SummedAreaTable> table_;
  Texel mean_;
};

}  // namespace tt
