#pragma once
// The MIP pyramid (Williams 1983): level 0 is the texture, each further level halves each axis
// (rounding down, never below 1) until 1 x 1. A 256 x 256 texture has 9 levels; a 1000 x 37 one has 10
// (1000 x 37, 500 x 18, ..., 1 x 1).
//
// Each level is built from the previous one by an area-weighted box: texel i of a level of width w covers
// [i/w, (i+1)/w) of the unit square, and its value is the average of the finer level over that interval,
// partial texels weighted by the fraction covered. For power-of-two sizes this is the classic 2 x 2 box.
// For any other size it still leaves no margins and keeps every level's mean equal to level 0's, because
// the intervals of a level partition [0, 1) exactly and every finer texel's weights add up to its share
// (pbrt-v4 resamples NPOT textures up to a power of two and leaves black margins; this does not resample).
// The filter is separable (x, then y); building from the previous level costs 4/3 of one pass in all.
//
// Other low-pass filters (tent, lanczos3, kaiser: see pyramid_kernel.h) are selectable. Every level is built
// from the previous one, not from level 0: each halving then needs a kernel of fixed width in fine texels
// (6 taps per axis for lanczos3) and the whole pyramid costs a fixed multiple of level 0, where filtering
// level k from level 0 would need kernels 2^k times wider, O(N log N) in all. The cascade of halvings is
// the filter applied at the coarser scale, which is what each level asks for.
#include <memory>
#include <vector>

#include "texture/image/image.h"
#include "texture/prefilter/pyramid_kernel.h"

namespace tt {

// Resizes `src` to new_w x new_h (down only, any ratio) with the given low-pass filter; taps beyond the
// edge follow `wrap`. Box ignores the wrap: its taps never leave the image.
Image downsample(const Image& src, int new_w, int new_h, PyramidKernel filter, WrapMode wrap);
inline Image box_downsample(const Image& src, int new_w, int new_h) {
  return downsample(src, new_w, new_h, PyramidKernel::Box, {});
}

// Number of levels for a w x h base: floor(log2(max(w, h))) + 1.
int mip_level_count(int w, int h);

class MipPyramid {
 public:
  // Builds levels 1..n-1; level 0 is `base` itself, which must outlive the pyramid. With a layout or a
  // format other than `base`'s, every level (level 0 included, as a copy) is stored in `layout` and
  // `format`. Levels are built from the float32 finer level, then rounded through `format` once.
  explicit MipPyramid(const Image& base, PyramidKernel filter = PyramidKernel::Box, WrapMode wrap = {},
                      TexelLayout layout = TexelLayout::RowMajor, TexelFormat format = TexelFormat::Float32);

  int levels() const { return int(coarser_.size()) + 1; }
  const Image& level(int i) const { return i == 0 ? *base_ : coarser_[size_t(i - 1)]; }

  size_t texel_count() const;  // all levels, level 0 included
  size_t bytes() const;        // all levels, level 0 included
  PyramidKernel filter() const { return filter_; }
  double build_ms() const { return build_ms_; }  // wall time of the constructor

 private:
  const Image* base_;
  Image base_copy_;  // level 0 in another layout or format than the texture's
  PyramidKernel filter_;
  double build_ms_ = 0.0;
  std::vector<Image> coarser_;
};

}  // namespace tt
