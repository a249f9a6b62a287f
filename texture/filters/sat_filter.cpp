#include "texture/filters/sat_filter.h"

#include <algorithm>
#include <cmath>

namespace tt {
namespace {

double reduce_centre(double u, Wrap w) {
  if (!std::isfinite(u)) return reduce_coordinate(u, w);
  switch (w) {
    case Wrap::Repeat: return u - std::floor(u);
    case Wrap::Mirror: return u - 2.0 * std::floor(0.5 * u);
    default: return u;  // clamp and black are not periodic: pinned below, once the extent is known
  }
}

}  // namespace

TexelRect footprint_rect(const Footprint& fp, int w, int h, WrapMode wrap, double min_half) {
  constexpr double kMaxHalf = 1099511627776.0;  // 2^40 texels
  TexelRect r;
  r.cx = reduce_centre(fp.uv.x, wrap.u) * w;
  r.cy = reduce_centre(fp.uv.y, wrap.v) * h;
  const double hx = 0.5 * (std::abs(fp.dx.x) + std::abs(fp.dy.x)) * w;
  const double hy = 0.5 * (std::abs(fp.dx.y) + std::abs(fp.dy.y)) * h;
  r.finite = std::isfinite(hx) && std::isfinite(hy);
  r.hx = r.finite ? std::clamp(hx, min_half, kMaxHalf) : kMaxHalf;
  r.hy = r.finite ? std::clamp(hy, min_half, kMaxHalf) : kMaxHalf;
  // Clamp and black extend the texture by a constant (the edge texels, or 0) along the axis: a filter
  // lying wholly beyond an edge reads the same wherever it lies there, so its centre is moved to touch
  // the edge. Exact, and it keeps the prefix differences from cancelling (a second difference of values
  // ~d^2 far away loses d^2 / h^2 of its precision).
  auto pin = [](double c, double half, int n, Wrap wr) {
    return wr == Wrap::Clamp || wr == Wrap::Black ? std::clamp(c, -half, n + half) : c;
  };
  r.cx = pin(r.cx, r.hx, w, wrap.u);
  r.cy = pin(r.cy, r.hy, h, wrap.v);
  return r;
}

SatFilter::SatFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      wrap_(opt.wrap),
      table_(std::make_unique<SummedAreaTable>(tex_->base())),
      mean_(texel_mean(tex_->base())) {}

Texel SatFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const TexelRect r = footprint_rect(fp, tex_->width(), tex_->height(), wrap_, 0.5);
  if (stats) stats->add_level(0, 1.0);
  if (!r.finite) return mean_;
  const glm::dvec4 m =
      table_->box_mean(r.cx - r.hx, r.cx + r.hx, r.cy - r.hy, r.cy + r.hy, wrap_, stats ? &stats->texels : nullptr);
  return Texel(m);
}

}  // namespace tt
