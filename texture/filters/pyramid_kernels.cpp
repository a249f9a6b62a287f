#include "texture/filters/pyramid_kernels.h"

#include <algorithm>
#include <cstddef>

namespace tt {
namespace {

// The kernels read footprints as 6 consecutive doubles and write texels as 4 consecutive floats.
static_assert(sizeof(Footprint) == 6 * sizeof(double) && offsetof(Footprint, dx) == 2 * sizeof(double) &&
              offsetof(Footprint, dy) == 4 * sizeof(double));
static_assert(sizeof(Texel) == 4 * sizeof(float));

// The tiled address the kernels compute (texture/filters/simd/trilinear_kernel.inc: tiled_row, tiled_col) is this
// layout's, with the tile side written out.
static_assert(kTileShift == 3, "the trilinear kernels' tiled addressing assumes 8 x 8 tiles");

// float32 RGBA, < 2^31 stored texels, row-major without padding or tiled with whole tiles (the padding
// with_layout adds, texture/image/image.h).
bool kernel_storage(const Image& img) {
  if (img.format != TexelFormat::Float32 || img.width <= 0 || img.height <= 0 || img.texels.size() >= (size_t(1) << 31))
    return false;
  if (img.layout == TexelLayout::RowMajor) return img.texels.size() == img.texel_count();
  return img.tiles_x == tiles_for(img.width) &&
         img.texels.size() == size_t(img.tiles_x) * size_t(tiles_for(img.height)) * size_t(kTileSide * kTileSide);
}

bool repeat(WrapMode w) { return w.u == Wrap::Repeat && w.v == Wrap::Repeat; }

class FootprintKernelPlan final : public BatchPlan {
 public:
  FootprintKernelPlan(const LevelsView& view, const SimdKernels& k) : view_(view), k_(k) {}
  void run(std::span<const Footprint> fps, std::span<Texel> out) const override {
    k_.footprints(view_.pyramid(), reinterpret_cast<const double*>(fps.data()), fps.size(),
                  reinterpret_cast<float*>(out.data()));
  }
  void run(const FootprintColumns& fps, size_t n, std::span<Texel> out) const override {
    const simd::FootprintFields f{{fps.u, fps.v, fps.dudx, fps.dvdx, fps.dudy, fps.dvdy}};
    k_.fields(view_.pyramid(), f, n, reinterpret_cast<float*>(out.data()));
  }

 private:
  LevelsView view_;
  const SimdKernels& k_;
};

}  // namespace

const SimdKernels* simd_kernels(SimdPath path) {
#if TT_X86_KERNELS
  // sat's kernel works on one item's 4 channels (256 bits): the same for both paths.
  static const SimdKernels avx2{simd::trilinear_footprints_avx2, simd::trilinear_fields_avx2,
                                simd::trilinear_at_lod_avx2, simd::sat_boxes_avx2};
  static const SimdKernels avx512{simd::trilinear_footprints_avx512, simd::trilinear_fields_avx512,
                                  simd::trilinear_at_lod_avx512, simd::sat_boxes_avx2};
  if (path == SimdPath::Avx2) return &avx2;
  if (path == SimdPath::Avx512) return &avx512;
#else
  (void)path;
#endif
  return nullptr;
}

LevelsView::LevelsView(const Image& level0, WrapMode wrap) {
  p_.levels = levels_.data();
  ok_ = repeat(wrap) && add(level0);
}

LevelsView::LevelsView(const MipPyramid& pyramid, WrapMode wrap) {
  p_.levels = levels_.data();
  ok_ = repeat(wrap) && pyramid.levels() <= int(levels_.size());
  for (int i = 0; ok_ && i < pyramid.levels(); ++i) ok_ = add(pyramid.level(i));
}

// Appends a level if the kernels can read it: their storage, and the size they derive from level 0's.
bool LevelsView::add(const Image& img) {
  const int32_t tiled = img.layout == TexelLayout::Tiled;
  if (p_.count == 0) p_.width = img.width, p_.height = img.height, p_.tiled = tiled;
  if (!kernel_storage(img) || tiled != p_.tiled || img.width != std::max(1, p_.width >> p_.count) ||
      img.height != std::max(1, p_.height >> p_.count))
    return false;
  levels_[size_t(p_.count++)] = {reinterpret_cast<const float*>(img.texels.data()), img.width, img.height};
  return true;
}

std::unique_ptr<const BatchPlan> footprint_kernel_plan(const LevelsView& view, SimdPath path) {
  const SimdKernels* k = simd_kernels(path);
  if (!k || !view.ok()) return nullptr;
  return std::make_unique<FootprintKernelPlan>(view, *k);
}

}  // namespace tt
