#include "texture/prefilter/ripmap.h"

#include <algorithm>

#include "texture/prefilter/pyramid.h"

namespace tt {

RipMap::RipMap(const Image& base, PyramidKernel filter, WrapMode wrap, TexelLayout layout, TexelFormat format)
    : base_(&base), nu_(mip_level_count(base.width, 1)), nv_(mip_level_count(1, base.height)) {
  images_.resize(size_t(nu_) * size_t(nv_));
  for (int j = 0; j < nv_; ++j)
    for (int i = 0; i < nu_; ++i) {
      if (i == 0 && j == 0) continue;
      if (j == 0) {
        const Image& left = image(i - 1, 0);
        images_[size_t(i)] = downsample(left, std::max(1, left.width / 2), left.height, filter, wrap);
      } else {
        const Image& up = image(i, j - 1);
        images_[size_t(j) * size_t(nu_) + size_t(i)] =
            downsample(up, up.width, std::max(1, up.height / 2), filter, wrap);
      }
    }
  if (layout != base.layout || format != base.format) {  // as MipPyramid: reordered, then rounded
    base_copy_ = stored_as(base, layout, format);
    base_ = &base_copy_;
    for (size_t k = 1; k < images_.size(); ++k) images_[k] = stored_as(images_[k], layout, format);
  }
}

size_t RipMap::texel_count() const {
  size_t n = 0;
  for (int j = 0; j < nv_; ++j)
    for (int i = 0; i < nu_; ++i) n += image(i, j).texel_count();
  return n;
}

size_t RipMap::bytes() const {
  size_t n = 0;
  for (int j = 0; j < nv_; ++j)
    for (int i = 0; i < nu_; ++i) n += image(i, j).bytes();
  return n;
}

}  // namespace tt
