#pragma once
// The classic filters: point and bilinear on level 0, and the two MIP-map filters.
//
//   point        the nearest level-0 texel; no footprint.
//   bilinear     level 0, bilinear; no footprint.
//   mip-nearest  the level nearest to the footprint's lod (round half up), bilinear inside it.
//   trilinear    bilinear in the two levels around lod, blended linearly in lod (Williams 1983).
//                Blending is continuous at every level boundary, 0 -> 1 included (pbrt-v4 returns level
//                0 unblended for lod < 1).
#include <optional>
#include <vector>

#include "texture/filters/filter.h"
#include "texture/prefilter/level_parts.h"
#include "texture/core/lod.h"
#include "texture/filters/simd/kernels.h"
#include "texture/prefilter/texture.h"

namespace tt {

// Bilinear reads of float32 images without the general path's branches (basic_filters.cpp): each image's
// texels, size and address tables (texture/prefilter/level_parts.h) under the filter's wrap modes. Empty unless
// every image is float32 and narrower and shorter than kMaxSide, neither axis wraps to black, and every
// image's parts fit in 32 bits. Not copyable: the levels point into the tables, and read() into the levels.
//
// Two builds of the read: baseline x86-64 (basic_filters.cpp) and, taken where the CPU has AVX2 (unless
// TT_SIMD=scalar), texture/filters/simd/fast_read_avx2.cpp, whose floors are single SSE4.1 instructions. Same bits.
class FastLevels {
 public:
  using Level = simd::FastLevel;  // rows and cols from LevelParts::row0, col0
  FastLevels() = default;
  FastLevels(const std::vector<const Image*>& images, WrapMode wrap);
  // Sides below this: the read's texel coordinates, in [-W - 1/2, 2W - 1/2], stay within int32 lanes.
  static constexpr int kMaxSide = 1 << 30;
  FastLevels(const FastLevels&) = delete;
  FastLevels& operator=(const FastLevels&) = delete;
  bool empty() const { return levels_.empty(); }
  const Level& operator[](size_t i) const { return levels_[i]; }
  // The levels as the AVX2 reads take them, level 0 being width x height for the lod.
  simd::FastRead read(int width, int height) const;
  // Whether the filters take the AVX2 reads (active_simd_path() is not scalar); false when empty.
  bool wide() const { return wide_; }

 private:
  std::vector<LevelParts> parts_;
  std::vector<Level> levels_;
  WrapMode wrap_;
  bool wide_ = false;
};

class PointFilter final : public TextureFilter {
 public:
  PointFilter(TexturePtr tex, const FilterOptions& opt) : tex_(std::move(tex)), wrap_(opt.wrap) {}
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "point";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return tex_->base().bytes(); }

 private:
  TexturePtr tex_;
  WrapMode wrap_;
};

class BilinearFilter final : public TextureFilter {
 public:
  BilinearFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "bilinear";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return tex_->base().bytes(); }
  std::unique_ptr<const BatchPlan> batch_plan(SimdPath path) const override;  // the trilinear kernels, one level
  const Image& image() const { return tex_->base(); }
  WrapMode wrap() const { return wrap_; }

 private:
  Texel lookup_baseline(const Footprint& fp, LookupStats* stats) const;  // all but the AVX2 read

  TexturePtr tex_;
  WrapMode wrap_;
  FastLevels fast_;        // the base, when it takes the fast read
  simd::FastRead read_{};  // fast_.read(), when fast_.wide()
};

class MipNearestFilter final : public TextureFilter {
 public:
  MipNearestFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "mip-nearest";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return pyramid_->bytes(); }

 private:
  TexturePtr tex_;
  const MipPyramid* pyramid_;
  WrapMode wrap_;
};

// Point k of n spread evenly along `axis` (its full length) about uv: (k + 1/2) / n - 1/2 of the way.
// Defined in basic_filters.cpp, which is built without floating-point contraction: the scalar probes
// (sum_along) and the batched ones (batch_lookup.cpp, default flags) then get the same points in every
// build, -march=native included, where an inline copy could become a fused multiply-add in one unit.
glm::dvec2 probe_point(glm::dvec2 uv, glm::dvec2 axis, int k, int n);

class TrilinearFilter final : public TextureFilter {
 public:
  TrilinearFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "trilinear";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return pyramid_->bytes(); }
  std::unique_ptr<const BatchPlan> batch_plan(SimdPath path) const override;

  // Trilinear at an explicit lod (the one-probe anisotropic lookup's, and the batched probes' definition).
  Texel at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const;
  // The sum, in double and in the order k = 0 .. n-1, of at_lod(probe_point(uv, axis, k, n), lod): the
  // anisotropic probes with the level choice made once.
  glm::dvec4 sum_along(glm::dvec2 uv, glm::dvec2 axis, int n, double lod) const;
  const MipPyramid& pyramid() const { return *pyramid_; }
  WrapMode wrap() const { return wrap_; }

 private:
  Texel lookup_baseline(const Footprint& fp, LookupStats* stats) const;  // all but the AVX2 read
  Texel at_lod_inline(glm::dvec2 uv, double lod, LookupStats* stats) const;
  // at_lod's general path: any storage, wrap and layout, counting mode and statistics.
  Texel at_levels(const LevelBlend& b, glm::dvec2 reduced, LookupStats* stats) const;

  TexturePtr tex_;
  const MipPyramid* pyramid_;
  WrapMode wrap_;
  FastLevels fast_;        // every level, when they take the fast read
  simd::FastRead read_{};  // fast_.read(), when fast_.wide()
  int levels_;             // pyramid_->levels(), kept (a division by sizeof(Image) a lookup)
};

}  // namespace tt
