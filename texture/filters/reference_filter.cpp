#include "texture/filters/reference_filter.h"

#include <algorithm>
#include <cmath>

#include "texture/filters/sample.h"

namespace tt {

ReferenceFilter::ReferenceFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      wrap_(opt.wrap),
      n_(std::max(1, int(std::ceil(std::sqrt(double(std::max(1, opt.reference_samples))))))),
      mean_(texel_mean(tex_->base())) {}

Texel ReferenceFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const bool finite =
      std::isfinite(fp.dx.x) && std::isfinite(fp.dx.y) && std::isfinite(fp.dy.x) && std::isfinite(fp.dy.y);
  if (stats) stats->add_level(0, 1.0);
  if (!finite) {
    if (stats) stats->lod = std::numeric_limits<double>::infinity();
    return mean_;
  }
  const Image& base = tex_->base();
  if (fp.dx == glm::dvec2(0.0) && fp.dy == glm::dvec2(0.0)) {
    if (stats) stats->texels += 4;
    return sample_bilinear(base, fp.uv, wrap_);
  }
  glm::dvec4 sum(0.0);
  const double step = 1.0 / n_;
  for (int j = 0; j < n_; ++j) {
    const double t = (j + 0.5) * step - 0.5;
    for (int i = 0; i < n_; ++i) {
      const double s = (i + 0.5) * step - 0.5;
      sum += glm::dvec4(sample_bilinear(base, fp.uv + s * fp.dx + t * fp.dy, wrap_));
    }
  }
  if (stats) stats->texels += 4LL * n_ * n_;
  return Texel(sum / double(n_ * n_));
}

}  // namespace tt
