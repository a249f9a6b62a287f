#pragma once
// `sat-tent`: a tent filter over the footprint's bounding rectangle from the second-order summed-area
// table (Heckbert 1986; texture/prefilter/sat_tent_table.h). The tent's half-widths are the rectangle's
// half-extents (texture/filters/sat_filter.h's footprint_rect), at least 1 texel each: a tent one texel wide over
// piecewise-constant texels is a smooth quadratic B-spline reconstruction, so magnification shows no
// blocks. Weights fall linearly to 0 at the rectangle's edge, so it blurs less than `sat` for the same
// rectangle (the tent's variance is h^2/6 against the box's h^2/3). NaN or infinite J give the mean.
#include <memory>

#include "texture/filters/filter.h"
#include "texture/prefilter/sat_tent_table.h"
#include "texture/prefilter/texture.h"

namespace tt {

class SatTentFilter final : public TextureFilter {
 public:
  SatTentFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "sat-tent";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return table_->bytes(); }

 private:
  TexturePtr tex_;
  WrapMode wrap_;
  std::unique_ptr<TentTable> table_;
  Texel mean_;
};

}  // namespace tt
