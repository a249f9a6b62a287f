#include "texture/filters/sample_packed.h"

#include <cstring>

namespace tt {

Texel sample_bilinear_packed(const Image& img, int64_t x0, int64_t x1, int64_t y0, int64_t y1, float tx, float ty) {
  const int64_t xs[2] = {x0, x1}, ys[2] = {y0, y1};
  // a, b, c, d. A texel outside (black) reads code 0, which decodes to +0 in both formats: no branch later.
  size_t slot[4];
  bool inside[4];
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      inside[2 * j + i] = xs[i] >= 0 && ys[j] >= 0;
      slot[2 * j + i] = inside[2 * j + i] ? img.index(xs[i], ys[j]) : 0;
    }
  if (detail::active_counter) [[unlikely]] {
    for (int k = 0; k < 4; ++k)
      if (inside[k]) note_read(img.address(slot[k]), img.texel_bytes());
  }
  Texel v[4];
  if (img.format == TexelFormat::Half) {
    uint64_t h[4];
    for (int k = 0; k < 4; ++k) {
      h[k] = 0;
      if (inside[k]) std::memcpy(&h[k], &img.packed[2 * slot[k]], 8);
    }
    if (cpu_has_f16c()) {
      decode_half4_f16c(h, v);
    } else {
      for (int k = 0; k < 4; ++k) v[k] = decode_half(h[k]);
    }
  } else {
    const Srgb8Tables& tab = srgb8_tables();
    for (int k = 0; k < 4; ++k) v[k] = decode_srgb8(inside[k] ? img.packed[slot[k]] : 0u, tab);
  }
  // sample_bilinear_reduced's arithmetic, operation for operation.
  const Texel top = v[0] + (v[1] - v[0]) * tx, bottom = v[2] + (v[3] - v[2]) * tx;
  return top + (bottom - top) * ty;
}

}  // namespace tt
