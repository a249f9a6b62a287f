// Counting mode: reads and distinct cache lines seen through Image::fetch and PrefixTable::node.
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/measure/counted_lookup.h"
#include "texture/filters/filter_registry.h"

namespace tt {
namespace {

// A footprint half a texel wide on a 64^2 texture: lod < 0, trilinear reads level 0 alone, bilinearly
// around texel corner (x0 + 1, y0 + 1), i.e. the 2 x 2 block starting at (x0, y0).
Footprint at_block(int x0, int y0) {
  const double n = 64.0;
  return {{(x0 + 1) / n, (y0 + 1) / n}, {0.5 / n, 0.0}, {0.0, 0.5 / n}};
}

struct Count {
  long long reads, lines;
};

Count trilinear_count(TexelLayout layout, Footprint fp) {
  FilterOptions opt;
  opt.texel_layout = layout;
  auto f = make_filter("trilinear", make_texture(test::random_image(64, 64)), opt);
  LookupStats st;
  counted_lookup(*f, fp, st);
  return {st.reads, st.cache_lines};
}

// Row-major float RGBA, 64-byte aligned rows of 64 texels: a line is texels 4k..4k+3 of one row.
TEST(CacheCounter, RowMajorBilinearTouchesOneLinePerRowUnlessItStraddles) {
  EXPECT_EQ(trilinear_count(TexelLayout::RowMajor, at_block(4, 9)).lines, 2);  // x 4,5: one line a row
  EXPECT_EQ(trilinear_count(TexelLayout::RowMajor, at_block(3, 9)).lines, 4);  // x 3,4: two lines a row
  EXPECT_EQ(trilinear_count(TexelLayout::RowMajor, at_block(3, 9)).reads, 4);
}

// Tiled (Morton inside 8 x 8 tiles): a line is an aligned 2 x 2 block.
TEST(CacheCounter, TiledBilinearTouchesOneLineWhenTheBlockIsAligned) {
  EXPECT_EQ(trilinear_count(TexelLayout::Tiled, at_block(4, 8)).lines, 1);
  EXPECT_EQ(trilinear_count(TexelLayout::Tiled, at_block(3, 8)).lines, 2);
  EXPECT_EQ(trilinear_count(TexelLayout::Tiled, at_block(7, 7)).lines, 4);  // corner of four tiles
}

TEST(CacheCounter, CountersNestAndStopWhenDestroyed) {
  const Image img = test::random_image(8, 8);
  CacheLineCounter outer;
  img.fetch(0, 0, {});
  {
    CacheLineCounter inner;
    img.fetch(4, 0, {});
    img.fetch(5, 0, {});  // same line as (4, 0)
    EXPECT_EQ(inner.reads(), 2);
    EXPECT_EQ(inner.distinct(), 1);
  }
  img.fetch(1, 0, {});
  EXPECT_EQ(outer.reads(), 2);
  EXPECT_EQ(outer.distinct(), 1);
}

// What the filters report as texels read is what fetch / node saw, for every filter that counts. A texel
// (16 bytes, storage 64-byte aligned) lies in one line, so lines <= reads; a table node of up to 32 bytes
// (float64 x 4) on malloc's 16-byte alignment may span two.
TEST(CacheCounter, ReadsAgreeWithTheFiltersOwnTexelCount) {
  const TexturePtr tex = make_texture(test::random_image(128, 96, 5));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0), d(-0.04, 0.04);
  for (const FilterEntry& e : filter_catalog()) {
    auto f = e.make(tex, FilterOptions{});
    for (int k = 0; k < 50; ++k) {
      const Footprint fp{{u(rng), u(rng)}, {d(rng), d(rng)}, {d(rng), d(rng)}};
      LookupStats st;
      counted_lookup(*f, fp, st);
      if (!f->counts_reads()) {
        EXPECT_EQ(st.reads, -1) << e.name;
        EXPECT_EQ(st.cache_lines, -1) << e.name;
        continue;
      }
      ASSERT_EQ(st.reads, st.texels) << e.name;
      ASSERT_GE(st.cache_lines, 1) << e.name;
      const bool table = e.name.rfind("sat", 0) == 0;
      ASSERT_LE(st.cache_lines, (table ? 2 : 1) * st.reads) << e.name;
    }
  }
}

}  // namespace
}  // namespace tt
