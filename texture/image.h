#pragma once
// Texel storage: one image level, always four float32 channels (RGBA, linear light). 16 bytes a texel.
// Grey, grey-alpha and RGB sources are expanded on load (alpha = 1).
//
// Texel order in memory (`layout`, see texture/texel_layout.h): row-major (row 0 first; what loaders,
// OIIO and the tables expect), or tiled (8 x 8 tiles, Morton order inside, padded to whole tiles) for
// pyramid and rip-map levels. at() and fetch() hide the order: filters never compute an address.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "texture/aligned_allocator.h"
#include "texture/cache_lines.h"
#include "texture/texel_layout.h"
#include "texture/wrap.h"

namespace tt {

using Texel = glm::vec4;
inline constexpr size_t kBytesPerTexel = sizeof(Texel);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Texel, CacheAlignedAllocator<Texel>> texels;  // starts on a cache line
  TexelLayout layout = TexelLayout::RowMajor;
  int tiles_x = 0;  // Tiled: tiles per row of tiles

  Image() = default;
  Image(int w, int h, Texel fill = Texel(0.0f)) : width(w), height(h), texels(size_t(w) * size_t(h), fill) {}

  // Where texel (x, y), 0 <= x < width, 0 <= y < height, is stored.
  size_t index(int64_t x, int64_t y) const {
    if (layout == TexelLayout::RowMajor) return size_t(y) * size_t(width) + size_t(x);
    return tiled_index(x, y, tiles_x);
  }
  Texel& at(int x, int y) { return texels[index(x, y)]; }
  const Texel& at(int x, int y) const { return texels[index(x, y)]; }
  size_t texel_count() const { return size_t(width) * size_t(height); }  // padding not included
  size_t bytes() const { return texels.size() * kBytesPerTexel; }

  // The texel at integer index (x, y) after wrapping each axis; Black outside reads (0, 0, 0, 0).
  Texel fetch(int64_t x, int64_t y, WrapMode wrap) const {
    int64_t xi = wrap_index(x, width, wrap.u);
    int64_t yi = wrap_index(y, height, wrap.v);
    if (xi < 0 || yi < 0) return Texel(0.0f);
    const Texel& t = texels[index(xi, yi)];
    note_read(&t, sizeof(Texel));
    return t;
  }
};

// The same texels stored in `layout` (a copy; fetch and at() return the same values for every index).
Image with_layout(const Image& src, TexelLayout layout);

// Per-channel minimum and maximum over every texel: the range any non-negative-weight filter stays in.
struct TexelRange {
  Texel min{0.0f};
  Texel max{0.0f};
};
TexelRange texel_range(const Image& image);

// Mean of every texel, accumulated in double.
glm::dvec4 texel_mean(const Image& image);

}  // namespace tt
