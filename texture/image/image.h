#pragma once
// Texel storage: one image level, four channels (RGBA, linear light), float32 (16 bytes a texel) unless
// `format` says otherwise.
// Grey, grey-alpha and RGB sources are expanded on load (alpha = 1).
//
// Texel order in memory (`layout`, see texture/core/texel_layout.h): row-major (row 0 first; what loaders,
// OIIO and the tables expect), or tiled (8 x 8 tiles, Morton order inside, padded to whole tiles) for
// pyramid and rip-map levels. at() and fetch() hide the order: filters compute no address beyond adding a
// row_part() to a col_part().
//
// Texel format (`format`, see texture/core/texel_format.h): float32 in `texels` (the base texture, always), or
// half / srgb8 in `packed` for pyramid and rip-map levels. texel() and fetch() decode to linear float32;
// at() is the float32 storage itself and exists only for float32 images.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "texture/core/aligned_allocator.h"
#include "texture/core/cache_lines.h"
#include "texture/core/texel_format.h"
#include "texture/core/texel_layout.h"
#include "texture/core/wrap.h"

namespace tt {

using Texel = glm::vec4;
inline constexpr size_t kBytesPerTexel = sizeof(Texel);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Texel, CacheAlignedAllocator<Texel>> texels;  // starts on a cache line
  TexelLayout layout = TexelLayout::RowMajor;
  int tiles_x = 0;  // Tiled: tiles per row of tiles
  TexelFormat format = TexelFormat::Float32;
  std::vector<uint32_t, CacheAlignedAllocator<uint32_t>> packed;  // half: 2 words a texel, srgb8: 1

  Image() = default;
  Image(int w, int h, Texel fill = Texel(0.0f)) : width(w), height(h), texels(size_t(w) * size_t(h), fill) {}

  // Where texel (x, y), 0 <= x < width, 0 <= y < height, is stored: a row part plus a column part in
  // either layout (texture/core/texel_layout.h), so readers of a block compute one of each per row and column.
  size_t row_part(int64_t y) const {
    return layout == TexelLayout::RowMajor ? size_t(y) * size_t(width) : tiled_row_part(y, tiles_x);
  }
  size_t col_part(int64_t x) const { return layout == TexelLayout::RowMajor ? size_t(x) : tiled_col_part(x); }
  size_t index(int64_t x, int64_t y) const { return row_part(y) + col_part(x); }
  Texel& at(int x, int y) { return texels[index(x, y)]; }
  const Texel& at(int x, int y) const { return texels[index(x, y)]; }
  size_t texel_count() const { return size_t(width) * size_t(height); }  // padding not included
  size_t bytes() const { return format == TexelFormat::Float32 ? texels.size() * kBytesPerTexel : packed.size() * 4; }

  // Storage slot i (an index() result) decoded to linear float32. Float32 images pay one predictable branch.
  Texel texel(size_t i) const {
    if (format == TexelFormat::Float32) [[likely]]
      return texels[i];
    return decode_packed(i);
  }
  Texel decode_packed(size_t i) const {
    if (format == TexelFormat::Half) {
      uint64_t v;
      std::memcpy(&v, &packed[2 * i], 8);
      return decode_half(v);
    }
    return decode_srgb8(packed[i], srgb8_tables());
  }
  // Where slot i is stored and how many bytes it takes: what counting mode records for a read.
  const void* address(size_t i) const {
    if (format == TexelFormat::Float32) [[likely]]
      return &texels[i];
    return &packed[format == TexelFormat::Half ? 2 * i : i];
  }
  size_t texel_bytes() const { return bytes_per_texel(format); }

  // The texel at integer index (x, y) after wrapping each axis; Black outside reads (0, 0, 0, 0).
  Texel fetch(int64_t x, int64_t y, WrapMode wrap) const {
    int64_t xi = wrap_index(x, width, wrap.u);
    int64_t yi = wrap_index(y, height, wrap.v);
    if (xi < 0 || yi < 0) return Texel(0.0f);
    if (format != TexelFormat::Float32) [[unlikely]] {
      const size_t i = index(xi, yi);
      note_read(address(i), texel_bytes());
      return decode_packed(i);
    }
    const Texel& t = texels[index(xi, yi)];
    note_read(&t, sizeof(Texel));
    return t;
  }
};

// The same texels stored in `layout` (a copy; fetch and at() return the same values for every index).
Image with_layout(const Image& src, TexelLayout layout);

// The same texels (same layout, same slots) stored in `format`, each rounded through it
// (texture/core/texel_format.h); `src` must be float32.
Image with_format(const Image& src, TexelFormat format);

// A float32 image stored in `layout` and `format`: what pyramids and rip-maps keep of each level.
inline Image stored_as(const Image& src, TexelLayout layout, TexelFormat format) {
  Image ordered = with_layout(src, layout);
  return format == TexelFormat::Float32 ? ordered : with_format(ordered, format);
}

// Per-channel minimum and maximum over every texel: the range any non-negative-weight filter stays in.
struct TexelRange {
  Texel min{0.0f};
  Texel max{0.0f};
};
TexelRange texel_range(const Image& image);

// Mean of every texel, accumulated in double.
glm::dvec4 texel_mean(const Image& image);

}  // namespace tt
