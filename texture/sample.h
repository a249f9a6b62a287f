#pragma once
// Reconstruction inside one image: the two kernels every filter is built from.
#include <cmath>

#include "texture/filter.h"
#include "texture/image.h"

namespace tt {

// The texel whose cell contains uv (nearest neighbour). Reads 1 texel.
inline Texel sample_nearest(const Image& img, glm::dvec2 uv, WrapMode wrap) {
  double x = reduce_coordinate(uv.x, wrap.u) * img.width;
  double y = reduce_coordinate(uv.y, wrap.v) * img.height;
  return img.fetch(int64_t(std::floor(x)), int64_t(std::floor(y)), wrap);
}

// Bilinear interpolation between the four texel centres around uv (centres at (i + 0.5) / W). Reads 4.
inline Texel sample_bilinear(const Image& img, glm::dvec2 uv, WrapMode wrap) {
  double x = reduce_coordinate(uv.x, wrap.u) * img.width - 0.5;
  double y = reduce_coordinate(uv.y, wrap.v) * img.height - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  auto x0 = int64_t(fx), y0 = int64_t(fy);
  float tx = float(x - fx), ty = float(y - fy);
  Texel a = img.fetch(x0, y0, wrap), b = img.fetch(x0 + 1, y0, wrap);
  Texel c = img.fetch(x0, y0 + 1, wrap), d = img.fetch(x0 + 1, y0 + 1, wrap);
  Texel top = a + (b - a) * tx, bottom = c + (d - c) * tx;
  return top + (bottom - top) * ty;
}

}  // namespace tt
