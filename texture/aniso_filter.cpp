#include "texture/aniso_filter.h"

#include <algorithm>
#include <cmath>

#include "texture/footprint_axes.h"
#include "texture/lod.h"

namespace tt {

AnisoFilter::AnisoFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(tex), trilinear_(std::move(tex), opt), max_aniso_(std::max(1, opt.max_aniso)) {}

Texel AnisoFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const int w = tex_->width(), h = tex_->height();
  const FootprintAxes ax = footprint_axes(fp, w, h);
  int n = 1;
  double lod = lod_from_width(ax.major);  // -inf for J = 0, +inf for NaN / inf
  if (ax.finite() && ax.major > 0.0) {
    const double ratio = ax.minor > 0.0 ? ax.major / ax.minor : std::numeric_limits<double>::infinity();
    // A ratio within 1e-9 of an integer is that integer: the closed-form axes carry ~1e-15 of rounding,
    // and a rotated 4:1 footprint must not get 5 probes.
    n = ratio >= double(max_aniso_) ? max_aniso_ : std::max(1, int(std::ceil(ratio * (1.0 - 1e-9))));
    lod = std::log2(ax.major / n);
  }
  const LevelBlend b = blend_levels(lod, mip_level_count(w, h));
  if (stats) {
    stats->lod = lod;
    stats->add_level(b.fine, 1.0 - b.t);
    if (b.t > 0.0) stats->add_level(b.coarse, b.t);
    stats->texels += (b.t > 0.0 ? 8LL : 4LL) * n;
  }
  if (n == 1) return trilinear_.at_lod(fp.uv, lod, nullptr);
  const glm::dvec2 axis_uv = ax.major * ax.major_dir / glm::dvec2(w, h);
  glm::dvec4 sum(0.0);
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) / n - 0.5;
    sum += glm::dvec4(trilinear_.at_lod(fp.uv + s * axis_uv, lod, nullptr));
  }
  return Texel(sum / double(n));
}

}  // namespace tt
