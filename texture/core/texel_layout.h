#pragma once
// Texel layouts: the order texels of an image level are stored in.
//
//   row      row-major: texel (x, y) at y * W + x.
//   tiled    8 x 8 tiles stored tile row by tile row; inside a tile, Morton (Z) order, so each 64-byte
//            cache line (four 16-byte texels) holds a 2 x 2 block and each 256-byte quarter a 4 x 4 block.
//            Width and height are padded up to whole tiles (padding repeats the edge texels, never read).
//
// Why: with row-major float RGBA a line is a 4 x 1 strip, so a bilinear 2 x 2 read touches 2.5 lines on
// average and a footprint taller than it is wide touches one line per row; with 2 x 2 blocks the bilinear
// read touches 2.25 and any footprint about (w/2 + 1)(h/2 + 1). A tile (1 KiB) also keeps an 8-row
// neighbourhood inside one page, where row-major spreads it over 8 pages of a 1024-wide level.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace tt {

enum class TexelLayout { RowMajor, Tiled };

inline constexpr int kTileShift = 3;  // 8 x 8 texels a tile
inline constexpr int kTileSide = 1 << kTileShift;

// Bits of a 3-bit coordinate spread to the even positions: 0bcba -> 0b0c0b0a.
inline constexpr uint8_t kMortonSpread[8] = {0, 1, 4, 5, 16, 17, 20, 21};

// Separable addressing: in both layouts index(x, y) = row_part(y) + col_part(x), so a filter reading a
// block of texels computes one part per row and one per column instead of a full index per texel (the
// Morton index costs about a dozen instructions, four per bilinear read). Tiled: y gives the tile row and
// the odd Morton bits, x the tile column and the even ones; the low 2 * kTileShift bits of the two parts
// are disjoint and above them the tile numbers add, so the sum is the tile's start plus the Morton offset.
inline size_t tiled_row_part(int64_t y, int tiles_x) {
  return (size_t(y >> kTileShift) * size_t(tiles_x) << (2 * kTileShift)) | size_t(kMortonSpread[y & (kTileSide - 1)])
                                                                               << 1;
}
inline size_t tiled_col_part(int64_t x) {
  return size_t(x >> kTileShift) << (2 * kTileShift) | size_t(kMortonSpread[x & (kTileSide - 1)]);
}

inline size_t tiled_index(int64_t x, int64_t y, int tiles_x) { return tiled_row_part(y, tiles_x) + tiled_col_part(x); }

inline int tiles_for(int texels) { return (texels + kTileSide - 1) / kTileSide; }

// "row" / "tiled".
std::string_view to_string(TexelLayout layout);
std::optional<TexelLayout> parse_texel_layout(std::string_view name);

}  // namespace tt
