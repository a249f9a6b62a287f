// The tiled layout stores the same texels in another order: every index maps to one slot, every filter
// returns the same bits from a tiled pyramid / rip-map as from a row-major one.
#include <cstring>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/filter_registry.h"
#include "texture/core/texel_layout.h"

namespace tt {
namespace {

TEST(TexelLayout, TiledIndexIsABijectionOntoThePaddedTiles) {
  const int w = 21, h = 10;  // 3 x 2 tiles of 64
  std::set<size_t> seen;
  for (int y = 0; y < 2 * kTileSide; ++y)
    for (int x = 0; x < 3 * kTileSide; ++x) seen.insert(tiled_index(x, y, tiles_for(w)));
  EXPECT_EQ(seen.size(), size_t(6 * 64));
  EXPECT_EQ(*seen.rbegin(), size_t(6 * 64 - 1));
  EXPECT_EQ(tiles_for(h), 2);
}

TEST(TexelLayout, RowPartPlusColumnPartIsTheTileStartPlusTheMortonOffset) {
  // Image::index adds the two parts; here the index is built independently, bit by bit: tile number
  // times 64 plus x's bits on the even and y's on the odd positions. Exact integers: equality.
  const int tiles_x = 3;
  for (int64_t y = 0; y < 3 * kTileSide; ++y)
    for (int64_t x = 0; x < tiles_x * kTileSide; ++x) {
      size_t morton = 0;
      for (int b = 0; b < kTileShift; ++b)
        morton |= size_t((x >> b) & 1) << (2 * b) | size_t((y >> b) & 1) << (2 * b + 1);
      const size_t tile = size_t(y / kTileSide) * tiles_x + size_t(x / kTileSide);
      ASSERT_EQ(tiled_row_part(y, tiles_x) + tiled_col_part(x), tile * 64 + morton) << x << "," << y;
    }
  Image row(5, 4);
  EXPECT_EQ(row.row_part(3) + row.col_part(2), size_t(3 * 5 + 2));
}

TEST(TexelLayout, EachCacheLineHoldsOneAlignedTwoByTwoBlock) {
  // Morton order: indices 4k..4k+3 are the block (2i..2i+1) x (2j..2j+1), 64 bytes of float RGBA.
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      EXPECT_EQ(tiled_index(x, y, 2) / 4, tiled_index(x & ~1, y & ~1, 2) / 4) << x << "," << y;
}

TEST(TexelLayout, WithLayoutKeepsEveryTexelAndTheMean) {
  const Image row = test::random_image(37, 13, 3);
  const Image tiled = with_layout(row, TexelLayout::Tiled);
  EXPECT_EQ(tiled.texels.size(), size_t(5 * 2 * 64));  // padded to whole tiles
  for (int y = 0; y < row.height; ++y)
    for (int x = 0; x < row.width; ++x) ASSERT_EQ(std::memcmp(&row.at(x, y), &tiled.at(x, y), sizeof(Texel)), 0);
  // Same texels summed in a different order: double accumulation of 481 values in [0, 1) agrees to ~1e-15.
  const glm::dvec4 a = texel_mean(row), b = texel_mean(tiled);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-12);
  const Image back = with_layout(tiled, TexelLayout::RowMajor);
  EXPECT_EQ(std::memcmp(back.texels.data(), row.texels.data(), row.bytes()), 0);
}

TEST(TexelLayout, TexelStorageStartsOnACacheLine) {
  const Image img = test::random_image(5, 3);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(img.texels.data()) % kCacheLineBytes, 0u);
}

// Bit-for-bit: the filters' arithmetic does not depend on where a texel lives, so any difference is a bug
// in the addressing (tolerance zero).
TEST(TexelLayout, EveryFilterGivesTheSameBitsTiledAndRowMajor) {
  const TexturePtr tex = make_texture(test::random_image(100, 60, 7));  // not a multiple of the tile
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 1.5), d(-0.05, 0.05);
  std::vector<Footprint> fps(300);
  for (Footprint& fp : fps) fp = {{u(rng), u(rng)}, {d(rng), d(rng)}, {d(rng), d(rng)}};
  for (Wrap wrap : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black}) {
    FilterOptions row_opt;
    row_opt.wrap = {wrap, wrap};
    FilterOptions tiled_opt = row_opt;
    tiled_opt.texel_layout = TexelLayout::Tiled;
    for (const FilterEntry& e : filter_catalog()) {
      if (e.name.rfind("oiio", 0) == 0 || e.name == "reference") continue;  // own storage / slow
      auto a = e.make(tex, row_opt), b = e.make(tex, tiled_opt);
      for (const Footprint& fp : fps) {
        const Texel x = a->lookup(fp, nullptr), y = b->lookup(fp, nullptr);
        ASSERT_EQ(std::memcmp(&x, &y, sizeof(Texel)), 0) << e.name << " wrap " << int(wrap);
      }
    }
  }
}

}  // namespace
}  // namespace tt
