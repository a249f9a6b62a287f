#pragma once
// `aniso`: GPU-style anisotropic filtering (the rule of the Vulkan and Direct3D specifications).
//
// From the footprint's ellipse in level-0 texels (texture/core/footprint_axes.h: the singular values
// s1 >= s2 of diag(W, H) * J, chosen over the parallelogram's edge lengths because they are the true
// axes for sheared J and do not change when the footprint turns):
//   N   = min(ceil(s1 / s2), max_aniso)      probes (N = max_aniso when s2 = 0)
//   lod = log2(s1 / N)                       every probe is trilinear at this level
//   probe k = uv + ((k + 1/2) / N - 1/2) * s1 * major_dir, k = 0 .. N-1, in texels, weights 1/N
// so the probes tile the major axis's full length s1 (a pixel step, like lod.h's width), each covering
// s1 / N of it. When N is clamped the probes are too few to cover the axis at their level and the
// result aliases less than trilinear but more than EWA; that is the clamp's documented trade.
// NaN or infinite J read the coarsest level (the texture's average) at uv; J = 0 reads level 0.
#include <vector>

#include "texture/filters/basic_filters.h"
#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

class AnisoFilter final : public TextureFilter {
 public:
  AnisoFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "aniso";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return trilinear_.bytes(); }
  // The probes of a run of footprints through the trilinear-at-lod kernel together.
  std::unique_ptr<const BatchPlan> batch_plan(SimdPath path) const override;

  // What a lookup reads: n probes, all trilinear at `lod`, at probe_uv(fp, k) for k = 0 .. n-1, averaged
  // in double (n = 1: the one probe at fp.uv). lookup (through TrilinearFilter::sum_along) and the batched
  // lookup both follow this plan.
  struct Probes {
    int n = 1;
    double lod = 0.0;
    glm::dvec2 axis_uv{0.0};  // the major axis's full length s1, in uv (n > 1 only)
  };
  Probes probes(const Footprint& fp) const;
  static glm::dvec2 probe_uv(const Footprint& fp, const Probes& pr, int k) {
    return probe_point(fp.uv, pr.axis_uv, k, pr.n);
  }
  const TrilinearFilter& trilinear() const { return trilinear_; }

 private:
  TexturePtr tex_;
  TrilinearFilter trilinear_;
  int max_aniso_;
  static constexpr int kLog2Table = 1024;  // the command line's largest max_aniso; beyond it, libm's log2
  std::vector<double> log2_n_;             // log2(n), n = 0 .. min(max_aniso_, kLog2Table) (entry 0 unused)
};

}  // namespace tt
