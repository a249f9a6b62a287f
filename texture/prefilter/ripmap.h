#pragma once
// The rip-map: every image R(i, j) of size w_i x h_j, where w_0 = W, w_{i+1} = max(1, floor(w_i / 2))
// down to 1 (likewise h_j), the same floor-halving rule as the MIP pyramid (texture/prefilter/pyramid.h), so a
// 1000 x 37 texture has 10 x 6 images. Each image is built by the pyramid's area-weighted box
// (tt::box_downsample; or the low-pass filter FilterOptions::mip_filter names, as for the pyramid),
// halving one axis of its neighbour: R(i, 0) from R(i-1, 0), R(i, j) from R(i, j-1); with the box, means
// are kept exactly as in the pyramid, for any size.
//
// Memory: (sum_i w_i) (sum_j h_j) texels. For 2^k x 2^k that is (2^(k+1) - 1)^2, a ratio to the base of
// (2 - 2^-k)^2 -> 4 (16 x 16: 31^2 = 961 texels, 3.754; 1024^2: 2047^2 = 4 190 209, 3.996), against the
// pyramid's 4/3.
#include <vector>

#include "texture/image/image.h"
#include "texture/prefilter/pyramid_kernel.h"

namespace tt {

class RipMap {
 public:
  // R(0, 0) is `base` itself, which must outlive the rip-map.
  // With a layout or format other than `base`'s, every image (R(0, 0) included, as a copy) is stored in
  // `layout` and `format`, each built from float32 neighbours and rounded once (as MipPyramid).
  explicit RipMap(const Image& base, PyramidKernel filter = PyramidKernel::Box, WrapMode wrap = {},
                  TexelLayout layout = TexelLayout::RowMajor, TexelFormat format = TexelFormat::Float32);

  int levels_u() const { return nu_; }
  int levels_v() const { return nv_; }
  const Image& image(int i, int j) const {
    return i == 0 && j == 0 ? *base_ : images_[size_t(j) * size_t(nu_) + size_t(i)];
  }

  size_t texel_count() const;  // every image, R(0, 0) included
  size_t bytes() const;        // storage, tile padding included

 private:
  const Image* base_;
  Image base_copy_;  // R(0, 0) in another layout or format than the texture's
  int nu_, nv_;
  std::vector<Image> images_;  // j * nu + i; entry 0 unused (it is the base)
};

}  // namespace tt
