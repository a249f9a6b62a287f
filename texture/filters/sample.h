#pragma once
// Reconstruction inside one image: the two kernels every filter is built from.
#include <cmath>

#include "texture/filters/filter.h"
#include "texture/image/image.h"
#include "texture/filters/sample_packed.h"

namespace tt {

// The texel whose cell contains uv (nearest neighbour). Reads 1 texel.
inline Texel sample_nearest(const Image& img, glm::dvec2 uv, WrapMode wrap) {
  double x = reduce_coordinate(uv.x, wrap.u) * img.width;
  double y = reduce_coordinate(uv.y, wrap.v) * img.height;
  return img.fetch(int64_t(std::floor(x)), int64_t(std::floor(y)), wrap);
}

// Bilinear interpolation between the four texel centres around uv (centres at (i + 0.5) / W). Reads 4.
// The same reads and arithmetic as four Image::fetch calls, with each axis wrapped once instead of once
// per texel and the counting-mode check made once: this is the innermost loop of every MIP filter.
// sample_bilinear_reduced takes uv already through reduce_coordinate (filters that read several levels at
// one uv reduce it once); sample_bilinear reduces it itself. Both give the same bits.
[[gnu::always_inline]] inline Texel sample_bilinear_reduced(const Image& img, glm::dvec2 reduced, WrapMode wrap) {
  double x = reduced.x * img.width - 0.5;
  double y = reduced.y * img.height - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  auto x0 = int64_t(fx), y0 = int64_t(fy);
  float tx = float(x - fx), ty = float(y - fy);
  const int64_t xs[2] = {wrap_index(x0, img.width, wrap.u), wrap_index(x0 + 1, img.width, wrap.u)};
  const int64_t ys[2] = {wrap_index(y0, img.height, wrap.v), wrap_index(y0 + 1, img.height, wrap.v)};
  if (img.format != TexelFormat::Float32) [[unlikely]]
    return sample_bilinear_packed(img, xs[0], xs[1], ys[0], ys[1], tx, ty);
  const Texel* p[4] = {nullptr, nullptr, nullptr, nullptr};  // a, b, c, d; null: black outside
  // Two column and two row parts instead of four indices (an outside -1 makes a part never used).
  const size_t cols[2] = {img.col_part(xs[0]), img.col_part(xs[1])};
  const size_t rows[2] = {img.row_part(ys[0]), img.row_part(ys[1])};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      if (xs[i] >= 0 && ys[j] >= 0) p[2 * j + i] = &img.texels[rows[j] + cols[i]];
  if (detail::active_counter) [[unlikely]] {
    for (const Texel* t : p)
      if (t) note_read(t, sizeof(Texel));
  }
  const Texel zero(0.0f);
  const Texel& a = p[0] ? *p[0] : zero;
  const Texel& b = p[1] ? *p[1] : zero;
  const Texel& c = p[2] ? *p[2] : zero;
  const Texel& d = p[3] ? *p[3] : zero;
  Texel top = a + (b - a) * tx, bottom = c + (d - c) * tx;
  return top + (bottom - top) * ty;
}

inline glm::dvec2 reduce_uv(glm::dvec2 uv, WrapMode wrap) {
  return {reduce_coordinate(uv.x, wrap.u), reduce_coordinate(uv.y, wrap.v)};
}

inline Texel sample_bilinear(const Image& img, glm::dvec2 uv, WrapMode wrap) {
  return sample_bilinear_reduced(img, reduce_uv(uv, wrap), wrap);
}

}  // namespace tt
