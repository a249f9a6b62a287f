#include "texture/filters/sat_tent_filter.h"

#include "texture/filters/sat_filter.h"

namespace tt {

SatTentFilter::SatTentFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      wrap_(opt.wrap),
      table_(std::make_unique<TentTable>(tex_->base())),
      mean_(texel_mean(tex_->base())) {}

Texel SatTentFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const TexelRect r = footprint_rect(fp, tex_->width(), tex_->height(), wrap_, 1.0);
  if (stats) stats->add_level(0, 1.0);
  if (!r.finite) return mean_;
  return Texel(table_->tent_mean(r.cx, r.hx, r.cy, r.hy, wrap_, stats ? &stats->texels : nullptr));
}

}  // namespace tt
