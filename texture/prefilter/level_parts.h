#pragma once
// A level's address parts (texture/core/texel_layout.h) as two tables, one entry per row and per column index
// a reader can ask for after the texture's wrap modes, in either layout:
//
//   row(y) = row_part(wrap_index(y, H, wrap.v))   for y in [-H - 1 - M, 2H + M]
//   col(x) = col_part(wrap_index(x, W, wrap.u))   for x in [-W - 1 - M, 2W + M],   M = kPartsMargin
//
// Why that range: a coordinate reduced by reduce_coordinate (wrap.h) lies in [0, 1] (repeat), [0, 2]
// (mirror, but for a negative u so small that it comes back as itself, where u W - 1/2 is -1/2 all the
// same) or [-1, 2] (clamp), so a bilinear read's first index floor(u W - 1/2) and the one after it stay
// inside; and an EWA line (texture/filters/ewa_filter.h) inside the range reads its texels through a pointer into
// the table, wrapped, instead of copying them. The margin is for the coarsest levels, 1 or 2 texels wide,
// whose EWA lines run over several periods (on the receding plane, a range of [-n - 1, 2n] alone would
// leave such lines to be copied). For a black axis only the entries of [0, n) are parts (outside, wrap_index has
// no texel; the entries there repeat the clamp's and must not be read). Trilinear's fast bilinear read: four loads from
// two pairs of adjacent entries, no multiply, no Morton bits and no wrap compare.
//
// Entries are 32-bit: a level of 2^32 slots or more has no tables (level_parts returns nothing).
#include <cstdint>
#include <optional>
#include <vector>

#include "texture/image/image.h"

namespace tt {

inline constexpr int64_t kPartsMargin = 64;

// The first index an axis of n texels tabulates, and whether positions first .. last are all tabulated.
inline int64_t parts_first(int64_t n) { return -n - 1 - kPartsMargin; }
inline bool parts_cover(int64_t first, int64_t last, int64_t n) {
  return first >= parts_first(n) && last <= 2 * n + kPartsMargin;
}

struct LevelParts {
  std::vector<uint32_t> rows;  // row(y) at rows[y - parts_first(H)]
  std::vector<uint32_t> cols;  // col(x) at cols[x - parts_first(W)]
  int64_t width = 0, height = 0;
  // Pointers to row(0) and col(0): index them with y or x in the ranges above.
  const uint32_t* row0() const { return rows.data() - parts_first(height); }
  const uint32_t* col0() const { return cols.data() - parts_first(width); }
};

inline std::optional<LevelParts> level_parts(const Image& img, WrapMode wrap) {
  if (img.width <= 0 || img.height <= 0 || img.texels.size() > size_t(UINT32_MAX)) return std::nullopt;
  const auto axis = [](int64_t n, Wrap w, auto part) {
    const Wrap tabulated = w == Wrap::Black ? Wrap::Clamp : w;
    std::vector<uint32_t> t;
    for (int64_t i = parts_first(n); i <= 2 * n + kPartsMargin; ++i)
      t.push_back(uint32_t(part(wrap_index(i, n, tabulated))));
    return t;
  };
  LevelParts p;
  p.width = img.width;
  p.height = img.height;
  p.rows = axis(img.height, wrap.v, [&](int64_t y) { return img.row_part(y); });
  p.cols = axis(img.width, wrap.u, [&](int64_t x) { return img.col_part(x); });
  return p;
}

}  // namespace tt
