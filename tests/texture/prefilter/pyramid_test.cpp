// The MIP pyramid: level counts and sizes, storage, and exact means for any size.
#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/prefilter/pyramid.h"

namespace tt {
namespace {

TEST(Pyramid, Size256HasNineLevelsDownTo1x1) {
  Image base(256, 256, Texel(0.5f));
  MipPyramid mip(base);
  ASSERT_EQ(mip.levels(), 9);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(mip.level(i).width, 256 >> i);
    EXPECT_EQ(mip.level(i).height, 256 >> i);
  }
}

TEST(Pyramid, HoldsFourThirdsOfTheBaseTexels) {
  Image base(1024, 1024);
  MipPyramid mip(base);
  // 4^10 + 4^9 + ... + 1 = (4^11 - 1) / 3.
  EXPECT_EQ(mip.texel_count(), 1398101u);
  EXPECT_EQ(mip.bytes(), 1398101u * 16u);
  EXPECT_NEAR(double(mip.texel_count()) / double(base.texel_count()), 4.0 / 3.0, 1e-6);
}

TEST(Pyramid, NonPowerOfTwoLevelSizesHalveDownToOne) {
  Image base(1000, 37);
  MipPyramid mip(base);
  ASSERT_EQ(mip.levels(), 10);  // floor(log2(1000)) + 1
  const int widths[] = {1000, 500, 250, 125, 62, 31, 15, 7, 3, 1};
  const int heights[] = {37, 18, 9, 4, 2, 1, 1, 1, 1, 1};
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(mip.level(i).width, widths[i]) << "level " << i;
    EXPECT_EQ(mip.level(i).height, heights[i]) << "level " << i;
  }
}

TEST(Pyramid, PowerOfTwoLevelIsTheTwoByTwoBox) {
  Image base = test::random_image(8, 4, 7);
  Image half = box_downsample(base, 4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      Texel expect = (base.at(2 * x, 2 * y) + base.at(2 * x + 1, 2 * y) + base.at(2 * x, 2 * y + 1) +
                      base.at(2 * x + 1, 2 * y + 1)) *
                     0.25f;
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(half.at(x, y)[c], expect[c], 1e-6f);
    }
}

TEST(Pyramid, OddWidthSharesTheMiddleTexelByArea) {
  // 3 -> 1 averages all three; 3 -> 1 in two steps goes 3 -> 1 directly (floor(3/2) = 1).
  Image base(3, 1);
  base.at(0, 0) = Texel(0.0f);
  base.at(1, 0) = Texel(3.0f);
  base.at(2, 0) = Texel(6.0f);
  Image one = box_downsample(base, 1, 1);
  EXPECT_NEAR(one.at(0, 0).r, 3.0f, 1e-6f);
  // 5 -> 2: [0, 2.5) and [2.5, 5): the middle texel counts half in each.
  Image five(5, 1);
  for (int i = 0; i < 5; ++i) five.at(i, 0) = Texel(float(i));
  Image two = box_downsample(five, 2, 1);
  EXPECT_NEAR(two.at(0, 0).r, (0 + 1 + 0.5f * 2) / 2.5f, 1e-6f);
  EXPECT_NEAR(two.at(1, 0).r, (0.5f * 2 + 3 + 4) / 2.5f, 1e-6f);
}

// Every level's mean equals level 0's: the property that leaves no margins and no brightness drift.
class PyramidMean : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(PyramidMean, EveryLevelKeepsTheMean) {
  auto [w, h] = GetParam();
  Image base = test::random_image(w, h, unsigned(w * 131 + h));
  MipPyramid mip(base);
  const glm::dvec4 m0 = texel_mean(base);
  for (int i = 1; i < mip.levels(); ++i) {
    const glm::dvec4 mi = texel_mean(mip.level(i));
    for (int c = 0; c < 4; ++c)  // float32 texels: 1e-5 relative is ~100 ulps of headroom
      EXPECT_NEAR(mi[c], m0[c], 1e-5 * std::abs(m0[c])) << w << "x" << h << " level " << i << " channel " << c;
  }
  EXPECT_EQ(mip.level(mip.levels() - 1).texel_count(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Sizes, PyramidMean,
                         ::testing::Values(std::pair{256, 256}, std::pair{1000, 37}, std::pair{3, 5},
                                           std::pair{4096, 1}, std::pair{1, 4096}, std::pair{7, 7}, std::pair{129, 65},
                                           std::pair{1, 1}));

TEST(Pyramid, ConstantTextureStaysConstantEverywhere) {
  // A margin (pbrt-v4 issue 290) would show as texels darker than the constant.
  Image base(1000, 37, Texel(0.25f, 0.5f, 0.75f, 1.0f));
  MipPyramid mip(base);
  for (int i = 0; i < mip.levels(); ++i)
    for (const Texel& t : mip.level(i).texels)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(t[c], base.texels[0][c], 1e-6f) << "level " << i;
}

}  // namespace
}  // namespace tt
