#pragma once
// What the filters with SIMD kernels share to build their batch plans (batch_plan.h): the kernels of a
// SIMD path (texture/filters/simd/kernels.h), and a view of the levels they read, checked against what they
// can read.
//
// The kernels read float32 RGBA levels with fewer than 2^31 stored texels, row-major without padding or
// every level tiled with whole tiles (texture/core/texel_layout.h), of the sizes MipPyramid builds (level
// k is max(1, W >> k) x max(1, H >> k)), under repeat wrap on both axes. Anything else takes the scalar
// lookups, with the same results.
#include <array>
#include <memory>

#include "texture/core/simd_path.h"
#include "texture/core/wrap.h"
#include "texture/filters/batch_plan.h"
#include "texture/image/image.h"
#include "texture/prefilter/pyramid.h"
#include "texture/filters/simd/kernels.h"

namespace tt {

struct SimdKernels {
  void (*footprints)(const simd::PyramidView&, const double*, size_t, float*);
  void (*fields)(const simd::PyramidView&, const simd::FootprintFields&, size_t, float*);
  void (*at_lod)(const simd::PyramidView&, const double*, const double*, const double*, size_t, float*);
  void (*sat)(const simd::SatView&, const double*, const double*, const double*, const double*, size_t, float*);
};

// The kernels of `path` in this build; nullptr for the scalar path, and on builds without the x86 kernels.
// Whether the CPU has them is simd_path_supported(path).
const SimdKernels* simd_kernels(SimdPath path);

// The levels a kernel reads; `ok` false: the kernels cannot read them.
class LevelsView {
 public:
  LevelsView(const Image& level0, WrapMode wrap);        // one level (bilinear)
  LevelsView(const MipPyramid& pyramid, WrapMode wrap);  // every level (trilinear, aniso)
  LevelsView(const LevelsView& other) : levels_(other.levels_), p_(other.p_), ok_(other.ok_) {
    p_.levels = levels_.data();
  }
  LevelsView& operator=(const LevelsView&) = delete;

  bool ok() const { return ok_; }
  const simd::PyramidView& pyramid() const { return p_; }

 private:
  bool add(const Image& img);

  std::array<simd::LevelView, 32> levels_{};
  simd::PyramidView p_{};
  bool ok_ = false;
};

// The plan of the filters whose kernel takes whole footprints (bilinear on one level, trilinear): the
// `footprints` kernel, and the `fields` kernel for footprints held field by field.
// nullptr where the view is not ok or `path` has no kernels.
std::unique_ptr<const BatchPlan> footprint_kernel_plan(const LevelsView& view, SimdPath path);

}  // namespace tt
