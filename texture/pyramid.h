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
#include <memory>
#include <vector>

#include "texture/image.h"

namespace tt {

// Resizes `src` to new_w x new_h by the area-weighted box above (any ratio, down only).
Image box_downsample(const Image& src, int new_w, int new_h);

// Number of levels for a w x h base: floor(log2(max(w, h))) + 1.
int mip_level_count(int w, int h);

class MipPyramid {
 public:
  // Builds levels 1..n-1; level 0 is `base` itself, which must outlive the pyramid.
  explicit MipPyramid(const Image& base);

  int levels() const { return int(coarser_.size()) + 1; }
  const Image& level(int i) const { return i == 0 ? *base_ : coarser_[size_t(i - 1)]; }

  size_t texel_count() const;  // all levels, level 0 included
  size_t bytes() const;        // all levels, level 0 included

 private:
  const Image* base_;
  std::vector<Image> coarser_;
};

}  // namespace tt
