#include "texture/filters/aniso_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "texture/core/footprint_axes.h"
#include "texture/core/lod.h"
#include "texture/filters/pyramid_kernels.h"

namespace tt {

AnisoFilter::AnisoFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(tex), trilinear_(std::move(tex), opt), max_aniso_(std::max(1, opt.max_aniso)) {
  for (int n = 0; n <= std::min(max_aniso_, kLog2Table); ++n) log2_n_.push_back(n == 0 ? 0.0 : std::log2(double(n)));
}

AnisoFilter::Probes AnisoFilter::probes(const Footprint& fp) const {
  const int w = tex_->width(), h = tex_->height();
  const FootprintAxes ax = footprint_axes(fp, w, h);
  Probes pr;
  if (ax.finite() && ax.major > 0.0) {
    // s1 / s2 = s1^2 / |det M| (one division, not two after a square root: the lod waits on this chain,
    // and every probe on the lod).
    const double ratio = ax.det > 0.0 ? ax.major2 / ax.det : std::numeric_limits<double>::infinity();
    // A ratio within 1e-9 of an integer is that integer: the closed-form axes carry ~1e-15 of rounding,
    // and a rotated 4:1 footprint must not get 5 probes.
    pr.n = ratio >= double(max_aniso_) ? max_aniso_ : std::max(1, int(std::ceil(ratio * (1.0 - 1e-9))));
    // log2(s1 / n) as log2(s1^2) / 2 - log2(n): lod.h's table log2 (no libm call) on s1^2, in parallel
    // with the probe count, and log2(n) from a table made once.
    const double log2_n = size_t(pr.n) < log2_n_.size() ? log2_n_[size_t(pr.n)] : std::log2(double(pr.n));
    pr.lod = 0.5 * log2_any(ax.major2) - log2_n;
  } else {
    pr.lod = lod_from_width(ax.major);  // -inf for J = 0, +inf for NaN / inf
  }
  if (pr.n > 1) pr.axis_uv = ax.major * ax.major_dir / glm::dvec2(w, h);
  return pr;
}

Texel AnisoFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const Probes pr = probes(fp);
  if (stats) {
    const LevelBlend b = blend_levels(pr.lod, mip_level_count(tex_->width(), tex_->height()));
    stats->lod = pr.lod;
    stats->add_level(b.fine, 1.0 - b.t);
    if (b.t > 0.0) stats->add_level(b.coarse, b.t);
    stats->texels += (b.t > 0.0 ? 8LL : 4LL) * pr.n;
  }
  if (pr.n == 1) return trilinear_.at_lod(fp.uv, pr.lod, nullptr);
  return Texel(trilinear_.sum_along(fp.uv, pr.axis_uv, pr.n, pr.lod) / double(pr.n));
}

namespace {

// The probes of a run of footprints (AnisoFilter::probes, the scalar plan) go through the trilinear-at-lod
// kernel together, then each footprint averages its own in double, in probe order.
class AnisoPlan final : public BatchPlan {
 public:
  AnisoPlan(const AnisoFilter& f, const LevelsView& view, const SimdKernels& k) : f_(f), view_(view), k_(k) {}

  void run(std::span<const Footprint> fps, std::span<Texel> out) const override {
    constexpr size_t kRun = 256;  // footprints a run: its probes stay in L1 / L2
    std::vector<double> u, v, lod;
    std::vector<Texel> probe_out;
    std::array<int, kRun> count{};
    for (size_t first = 0; first < fps.size(); first += kRun) {
      const size_t n = std::min(kRun, fps.size() - first);
      u.clear(), v.clear(), lod.clear();
      for (size_t i = 0; i < n; ++i) {
        const Footprint& fp = fps[first + i];
        const AnisoFilter::Probes pr = f_.probes(fp);
        count[i] = pr.n;
        for (int j = 0; j < pr.n; ++j) {
          const glm::dvec2 uv = pr.n == 1 ? fp.uv : AnisoFilter::probe_uv(fp, pr, j);
          u.push_back(uv.x), v.push_back(uv.y), lod.push_back(pr.lod);
        }
      }
      probe_out.resize(u.size());
      k_.at_lod(view_.pyramid(), u.data(), v.data(), lod.data(), u.size(), reinterpret_cast<float*>(probe_out.data()));
      const Texel* r = probe_out.data();
      for (size_t i = 0; i < n; ++i) {
        if (count[i] == 1) {
          out[first + i] = *r++;
          continue;
        }
        glm::dvec4 sum(0.0);
        for (int j = 0; j < count[i]; ++j) sum += glm::dvec4(*r++);
        out[first + i] = Texel(sum / double(count[i]));
      }
    }
  }

 private:
  const AnisoFilter& f_;
  LevelsView view_;
  const SimdKernels& k_;
};

}  // namespace

std::unique_ptr<const BatchPlan> AnisoFilter::batch_plan(SimdPath path) const {
  const SimdKernels* k = simd_kernels(path);
  if (!k) return nullptr;
  const LevelsView view(trilinear_.pyramid(), trilinear_.wrap());
  if (!view.ok()) return nullptr;
  return std::make_unique<AnisoPlan>(*this, view, *k);
}

}  // namespace tt
