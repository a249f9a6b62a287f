#include "texture/basic_filters.h"

#include "texture/lod.h"
#include "texture/sample.h"

namespace tt {

Texel PointFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 1;
  }
  return sample_nearest(tex_->base(), fp.uv, wrap_);
}

Texel BilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(tex_->base(), fp.uv, wrap_);
}

MipNearestFilter::MipNearestFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)), wrap_(opt.wrap) {}

Texel MipNearestFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const double lod = lod_from_width(footprint_width_texels(fp, tex_->width(), tex_->height()));
  const int top = pyramid_->levels() - 1;
  int level = 0;
  if (lod >= double(top)) level = top;
  else if (lod > 0.0) level = int(std::floor(lod + 0.5));
  if (stats) {
    stats->lod = lod;
    stats->add_level(level, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(pyramid_->level(level), fp.uv, wrap_);
}

TrilinearFilter::TrilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)), wrap_(opt.wrap) {}

Texel TrilinearFilter::at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const {
  const LevelBlend b = blend_levels(lod, pyramid_->levels());
  const glm::dvec2 reduced = reduce_uv(uv, wrap_);
  Texel fine = sample_bilinear_reduced(pyramid_->level(b.fine), reduced, wrap_);
  if (b.t == 0.0) {
    if (stats) {
      stats->add_level(b.fine, 1.0);
      stats->texels += 4;
    }
    return fine;
  }
  Texel coarse = sample_bilinear_reduced(pyramid_->level(b.coarse), reduced, wrap_);
  if (stats) {
    stats->add_level(b.fine, 1.0 - b.t);
    stats->add_level(b.coarse, b.t);
    stats->texels += 8;
  }
  return fine + (coarse - fine) * float(b.t);
}

Texel TrilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const double lod = lod_from_width(footprint_width_texels(fp, tex_->width(), tex_->height()));
  if (stats) stats->lod = lod;
  return at_lod(fp.uv, lod, stats);
}

}  // namespace tt
