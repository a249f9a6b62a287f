#include "texture/filters/sat_filter.h"

#include "texture/filters/pyramid_kernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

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

namespace {

// The sat kernel's view of the filter's table; nullopt for a storage it does not read.
std::optional<simd::SatView> sat_view(const SummedAreaTable& t) {
  simd::SatView v{t.nodes(), 0, t.width(), t.height(), t.scale(), {0.0, 0.0, 0.0, 0.0}};
  for (int c = 0; c < 4; ++c) v.offset[c] = t.offset()[c];
  switch (t.storage()) {
    case SatStorage::Sum32: v.kind = 0; break;
    case SatStorage::Sum64:
      if (65535.0 * double(t.width()) * double(t.height()) >= 4503599627370496.0) return std::nullopt;
      v.kind = 1;
      break;
    case SatStorage::Double: v.kind = 2; break;
    case SatStorage::Float32: return std::nullopt;
  }
  return v;
}

// Each footprint's rectangle from footprint_rect (the scalar filter's), the boxes inside the table's
// [0, W] x [0, H] through the kernel, the rest (across a wrap boundary, NaN or infinite J) through lookup.
class SatPlan final : public BatchPlan {
 public:
  SatPlan(const SatFilter& f, const simd::SatView& view, const SimdKernels& k) : f_(f), view_(view), k_(k) {}

  void run(std::span<const Footprint> fps, std::span<Texel> out) const override {
    constexpr size_t kRun = 256;
    std::array<double, kRun> x1, x2, y1, y2;
    std::array<size_t, kRun> at;
    std::array<Texel, kRun> means;
    for (size_t first = 0; first < fps.size(); first += kRun) {
      const size_t n = std::min(kRun, fps.size() - first);
      size_t m = 0;
      for (size_t i = first; i < first + n; ++i) {
        const TexelRect r = footprint_rect(fps[i], view_.width, view_.height, f_.wrap(), 0.5);
        const double a = r.cx - r.hx, b = r.cx + r.hx, c = r.cy - r.hy, d = r.cy + r.hy;
        if (r.finite && a >= 0.0 && b <= view_.width && c >= 0.0 && d <= view_.height) {
          x1[m] = a, x2[m] = b, y1[m] = c, y2[m] = d, at[m++] = i;
        } else {
          out[i] = f_.lookup(fps[i], nullptr);
        }
      }
      k_.sat(view_, x1.data(), x2.data(), y1.data(), y2.data(), m, reinterpret_cast<float*>(means.data()));
      for (size_t j = 0; j < m; ++j) out[at[j]] = means[j];
    }
  }

 private:
  const SatFilter& f_;
  simd::SatView view_;
  const SimdKernels& k_;
};

}  // namespace

std::unique_ptr<const BatchPlan> SatFilter::batch_plan(SimdPath path) const {
  const SimdKernels* k = simd_kernels(path);
  const auto view = k ? sat_view(*table_) : std::nullopt;
  if (!view) return nullptr;
  return std::make_unique<SatPlan>(*this, *view, *k);
}

}  // namespace tt
