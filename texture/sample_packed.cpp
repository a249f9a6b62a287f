#include "texture/sample_packed.h"

#include <cstring>

namespace tt {

Texel sample_bilinear_packed(const Image& img, const int64_t xs[2], const int64_t ys[2], float tx, float ty) {
  const bool f16c = img.format == TexelFormat::Half && cpu_has_f16c();
  Texel v[4] = {Texel(0.0f), Texel(0.0f), Texel(0.0f), Texel(0.0f)};  // a, b, c, d; black outside
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      if (xs[i] < 0 || ys[j] < 0) continue;
      const size_t k = img.index(xs[i], ys[j]);
      note_read(img.address(k), img.texel_bytes());
      if (f16c) {
        uint64_t h;
        std::memcpy(&h, &img.packed[2 * k], 8);
        v[2 * j + i] = decode_half_f16c(h);
      } else {
        v[2 * j + i] = img.decode_packed(k);
      }
    }
  // sample_bilinear_reduced's arithmetic, operation for operation.
  const Texel top = v[0] + (v[1] - v[0]) * tx, bottom = v[2] + (v[3] - v[2]) * tx;
  return top + (bottom - top) * ty;
}

}  // namespace tt
