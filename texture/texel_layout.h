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

inline size_t tiled_index(int64_t x, int64_t y, int tiles_x) {
  const size_t tile = size_t(y >> kTileShift) * size_t(tiles_x) + size_t(x >> kTileShift);
  const size_t inside = size_t(kMortonSpread[x & (kTileSide - 1)]) | size_t(kMortonSpread[y & (kTileSide - 1)]) << 1;
  return (tile << (2 * kTileShift)) | inside;
}

inline int tiles_for(int texels) { return (texels + kTileSide - 1) / kTileSide; }

// "row" / "tiled".
std::string_view to_string(TexelLayout layout);
std::optional<TexelLayout> parse_texel_layout(std::string_view name);

}  // namespace tt
