#include "texture/image/image.h"

#include <algorithm>

#include <glm/common.hpp>

namespace tt {

TexelRange texel_range(const Image& image) {
  TexelRange r;
  const size_t slots =
      image.format == TexelFormat::Float32 ? image.texels.size() : image.packed.size() * 4 / image.texel_bytes();
  if (slots == 0) return r;
  r.min = r.max = image.texel(0);
  for (size_t i = 0; i < slots; ++i) {
    r.min = glm::min(r.min, image.texel(i));
    r.max = glm::max(r.max, image.texel(i));
  }
  return r;
}

glm::dvec4 texel_mean(const Image& image) {
  glm::dvec4 sum(0.0);
  if (image.format != TexelFormat::Float32) {
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) sum += glm::dvec4(image.texel(image.index(x, y)));
  } else if (image.layout == TexelLayout::RowMajor) {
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
      out.texels[out.index(x, y)] =
          src.at(int(std::min<int64_t>(x, src.width - 1)), int(std::min<int64_t>(y, src.height - 1)));
  return out;
}

Image with_format(const Image& src, TexelFormat format) {
  Image out;
  out.width = src.width;
  out.height = src.height;
  out.layout = src.layout;
  out.tiles_x = src.tiles_x;
  out.format = format;
  if (format == TexelFormat::Float32) {
    out.texels = src.texels;
    return out;
  }
  const size_t n = src.texels.size();  // every slot, tile padding included
  if (format == TexelFormat::Half) {
    out.packed.resize(2 * n);
    for (size_t i = 0; i < n; ++i) {
      const uint64_t v = encode_half(src.texels[i]);
      out.packed[2 * i] = uint32_t(v);
      out.packed[2 * i + 1] = uint32_t(v >> 32);
    }
  } else {
    out.packed.resize(n);
    for (size_t i = 0; i < n; ++i) out.packed[i] = encode_srgb8(src.texels[i]);
  }
  return out;
}

}  // namespace tt
