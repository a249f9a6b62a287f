// The rip-map: image sizes by the floor-halving rule, memory, means, and per-axis level selection.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/ripmap_filter.h"
#include "texture/measure/structure_info.h"

namespace tt {
namespace {

TEST(RipMap, SixteenSquareHasTwentyFiveImages) {
  Image base(16, 16, Texel(0.5f));
  RipMap rip(base);
  ASSERT_EQ(rip.levels_u(), 5);
  ASSERT_EQ(rip.levels_v(), 5);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(rip.image(i, j).width, 16 >> i);
      EXPECT_EQ(rip.image(i, j).height, 16 >> j);
    }
  EXPECT_EQ(rip.texel_count(), 31u * 31u);  // (16 + 8 + 4 + 2 + 1)^2
}

// (2^(k+1) - 1)^2 / 4^k -> 4; the pyramid's (4^(k+1) - 1) / 3 / 4^k -> 4/3.
TEST(RipMap, MemoryRatioApproachesFour) {
  Image base(1024, 1024);
  RipMap rip(base);
  MipPyramid mip(base);
  EXPECT_EQ(rip.texel_count(), 2047u * 2047u);  // 4 190 209
  EXPECT_EQ(rip.bytes(), 2047u * 2047u * 16u);
  EXPECT_NEAR(double(rip.texel_count()) / double(base.texel_count()), 4.0, 0.004);  // 3.99609
  EXPECT_NEAR(double(mip.texel_count()) / double(base.texel_count()), 4.0 / 3.0, 1e-6);
}

TEST(RipMap, NonPowerOfTwoImagesKeepTheMean) {
  Image base = test::random_image(1000, 37, 3);
  RipMap rip(base);
  ASSERT_EQ(rip.levels_u(), 10);  // 1000, 500, ..., 3, 1
  ASSERT_EQ(rip.levels_v(), 6);   // 37, 18, 9, 4, 2, 1
  EXPECT_EQ(rip.image(9, 5).width, 1);
  EXPECT_EQ(rip.image(3, 2).width, 125);
  EXPECT_EQ(rip.image(3, 2).height, 9);
  const glm::dvec4 m0 = texel_mean(base);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 10; ++i) {
      const glm::dvec4 m = texel_mean(rip.image(i, j));
      for (int c = 0; c < 4; ++c)  // float32 storage of each halving: ~1e-7 per step, 15 steps at most
        EXPECT_NEAR(m[c], m0[c], 1e-5 * m0[c]) << i << "," << j;
    }
}

TEST(RipMapFilter, LevelsComeFromTheAxisAlignedExtents) {
  RipMapFilter f(make_texture(test::random_image(64, 64, 2)), FilterOptions{});
  LookupStats st;
  f.lookup({{0.5, 0.5}, {8.0 / 64, 0.0}, {0.0, 2.0 / 64}}, &st);  // extents 8 x 2: image (3, 1)
  ASSERT_EQ(st.levels.size(), 1u);
  EXPECT_EQ(st.levels[0].level, 3);
  EXPECT_EQ(st.levels[0].level_v, 1);
  EXPECT_DOUBLE_EQ(st.levels[0].weight, 1.0);
  LookupStats frac;
  // Extents 6 x 1.5 texels (a rotated footprint's bounding box: 4 + 2, 1 + 0.5).
  f.lookup({{0.5, 0.5}, {4.0 / 64, 1.0 / 64}, {2.0 / 64, 0.5 / 64}}, &frac);
  ASSERT_EQ(frac.levels.size(), 4u);
  const double tu = std::log2(6.0) - 2, tv = std::log2(1.5);
  double total = 0.0;
  for (const LevelWeight& l : frac.levels) {
    const double wu = l.level == 2 ? 1 - tu : tu, wv = l.level_v == 0 ? 1 - tv : tv;
    EXPECT_NEAR(l.weight, wu * wv, 1e-12) << l.level << "," << l.level_v;  // products of doubles
    total += l.weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(StructureInfo, ListsTheRipMapAndTheTables) {
  TexturePtr tex = make_texture(Image(16, 16, Texel(0.2f)));  // 0.2 = 51 / 255: on the 8-bit grid
  const auto s = describe_structures(*tex);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[2].name, "rip-map");
  ASSERT_EQ(s[2].images.size(), 25u);
  EXPECT_EQ(s[2].images[1], std::make_pair(16, 8));
  EXPECT_EQ(s[2].images[24], std::make_pair(1, 1));
  EXPECT_EQ(s[2].bytes, 961u * 16u);
  EXPECT_EQ(s[3].name, "sat");
  EXPECT_EQ(s[3].element, "uint32 x 4");
  EXPECT_EQ(s[3].bytes, 17u * 17u * 4u * 4u);  // (W+1)(H+1) nodes x 4 channels x 4 bytes
  EXPECT_EQ(s[4].name, "sat-tent");
  EXPECT_EQ(s[4].bytes, 4u * 17u * 17u * 4u * 8u);  // four double tables
}

}  // namespace
}  // namespace tt
