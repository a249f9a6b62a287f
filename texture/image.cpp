#include "texture/image.h"

#include <algorithm>

#include <glm/common.hpp>

namespace tt {

TexelRange texel_range(const Image& image) {
  TexelRange r;
  if (image.texels.empty()) return r;
  r.min = r.max = image.texels.front();
  for (const Texel& t : image.texels) {
    r.min = glm::min(r.min, t);
    r.max = glm::max(r.max, t);
  }
  return r;
}

glm::dvec4 texel_mean(const Image& image) {
  glm::dvec4 sum(0.0);
  if (image.layout == TexelLayout::RowMajor) {
    for (const Texel& t : image.texels) sum += glm::dvec4(t);
  } else {  // the padding must not count
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) sum += glm::dvec4(image.at(x, y));
  }
  return image.texel_count() == 0 ? sum : sum / double(image.texel_count());
}

Image with_layout(const Image& src, TexelLayout layout) {
  Image out;
  out.width = src.width;
  out.height = src.height;
  out.layout = layout;
  if (layout == TexelLayout::RowMajor) {
    out.texels.resize(src.texel_count());
  } else {
    out.tiles_x = tiles_for(src.width);
    out.texels.resize(size_t(out.tiles_x) * size_t(tiles_for(src.height)) * size_t(kTileSide * kTileSide));
  }
  if (src.texel_count() == 0) return out;
  // Padding (tiled only) repeats the nearest edge texel, so min/max over the storage stay the image's.
  const int64_t pw = layout == TexelLayout::Tiled ? int64_t(out.tiles_x) * kTileSide : src.width;
  const int64_t ph = layout == TexelLayout::Tiled ? int64_t(tiles_for(src.height)) * kTileSide : src.height;
  for (int64_t y = 0; y < ph; ++y)
    for (int64_t x = 0; x < pw; ++x)
      out.texels[out.index(x, y)] = src.at(int(std::min<int64_t>(x, src.width - 1)), int(std::min<int64_t>(y, src.height - 1)));
  return out;
}

}  // namespace tt
