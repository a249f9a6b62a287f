#include "texture/filters/ripmap_filter.h"

#include <cmath>

#include "texture/core/lod.h"
#include "texture/filters/sample.h"

namespace tt {

RipMapFilter::RipMapFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      wrap_(opt.wrap),
      ripmap_(std::make_unique<RipMap>(tex_->base(), opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)) {}

Texel RipMapFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const double eu = (std::abs(fp.dx.x) + std::abs(fp.dy.x)) * tex_->width();
  const double ev = (std::abs(fp.dx.y) + std::abs(fp.dy.y)) * tex_->height();
  // A NaN on either axis means the differentials are broken: both axes go to the average.
  const bool broken = std::isnan(eu) || std::isnan(ev);
  const double lod_u = broken ? INFINITY : lod_from_width(eu), lod_v = broken ? INFINITY : lod_from_width(ev);
  const LevelBlend bu = blend_levels(lod_u, ripmap_->levels_u());
  const LevelBlend bv = blend_levels(lod_v, ripmap_->levels_v());
  if (stats) stats->lod = std::max(lod_u, lod_v);
  const int iu[2] = {bu.fine, bu.coarse}, iv[2] = {bv.fine, bv.coarse};
  const double wu[2] = {1.0 - bu.t, bu.t}, wv[2] = {1.0 - bv.t, bv.t};
  glm::dvec4 sum(0.0);
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      const double w = wu[a] * wv[b];
      if (w == 0.0) continue;
      sum += w * glm::dvec4(sample_bilinear(ripmap_->image(iu[a], iv[b]), fp.uv, wrap_));
      if (stats) {
        stats->levels.push_back({iu[a], iv[b], w});
        stats->texels += 4;
      }
    }
  return Texel(sum);
}

}  // namespace tt
