#pragma once
// A level's address parts (texture/texel_layout.h) as two tables, under repeat wrap: the bilinear read's
// two rows and two columns become four loads from adjacent entries, with no multiply, no Morton bits and
// no wrap compare.
//
//   rows[y + 1] = row_part(y mod H)   for y in [-1, H]      (H + 2 entries)
//   cols[x + 1] = col_part(x mod W)   for x in [-1, W]      (W + 2 entries)
//
// A reduced coordinate (wrap.h: in [0, 1]) puts a bilinear read's first index x0 = floor(u W - 1/2) in
// [-1, W - 1], so its texels are cols[x0 + 1] and cols[x0 + 2], both in the table. Parts are stored in 32
// bits (a level of 2^32 slots or more has no tables). Both layouts get them, so the fast paths read
// either in the same instructions and differ only in where the texels lie.
#include <cstdint>
#include <optional>
#include <vector>

#include "texture/image.h"

namespace tt {

struct RepeatParts {
  std::vector<uint32_t> rows;
  std::vector<uint32_t> cols;
};

inline std::optional<RepeatParts> repeat_parts(const Image& img) {
  if (img.width <= 0 || img.height <= 0 || img.texels.size() > size_t(UINT32_MAX)) return std::nullopt;
  RepeatParts p;
  p.rows.resize(size_t(img.height) + 2);
  p.cols.resize(size_t(img.width) + 2);
  for (int64_t y = -1; y <= img.height; ++y) p.rows[size_t(y + 1)] = uint32_t(img.row_part(wrap_index(y, img.height, Wrap::Repeat)));
  for (int64_t x = -1; x <= img.width; ++x) p.cols[size_t(x + 1)] = uint32_t(img.col_part(wrap_index(x, img.width, Wrap::Repeat)));
  return p;
}

}  // namespace tt
