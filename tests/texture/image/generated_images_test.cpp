// The generated test images: exact texel values from their formulas, and the properties the formulas
// promise (area-weighted checker, zone plate at Nyquist on the border, one grid line per period).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "texture/image/checkerboard.h"
#include "texture/image/generated_images.h"

namespace tt {
namespace {

const glm::dvec3 kColourA(0.9, 0.8, 0.7), kColourB(0.1, 0.2, 0.3);

TEST(GeneratedChecker, AlignedTexelsArePureColours) {
  // 32 texels, 4 checks: 8 texels per check, no edge inside a texel, so every texel is a or b exactly
  // (float of the double colour).
  const Image img = make_checker_image(32, 4, kColourA, kColourB);
  const Checkerboard board(4, kColourA, kColourB);
  ASSERT_EQ(img.width, 32);
  ASSERT_EQ(img.height, 32);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const glm::dvec3 want = board.value({(i + 0.5) / 32, (j + 0.5) / 32});
      for (int k = 0; k < 3; ++k) ASSERT_EQ(img.at(i, j)[k], float(want[k])) << i << "," << j;
      ASSERT_EQ(img.at(i, j).a, 1.0f);
    }
}

TEST(GeneratedChecker, UnalignedTexelsKeepTheExactMean) {
  // 10 texels, 3 checks: edges fall inside texels. The texels tile the unit square, so their mean is the
  // checkerboard's mean over it: per axis m = S(3) / 3 = 1 / 3, so (a + b) / 2 + (a - b) / 2 / 9.
  const Image img = make_checker_image(10, 3, kColourA, kColourB);
  const glm::dvec4 mean = texel_mean(img);
  for (int k = 0; k < 3; ++k)  // float texels: a few ulps of 1
    EXPECT_NEAR(mean[k], 0.5 * (kColourA[k] + kColourB[k]) + 0.5 * (kColourA[k] - kColourB[k]) / 9.0, 1e-6);
  // Texel 3 spans [0.3, 0.4] in u; the edge u = 1/3 splits it 1/3 : 2/3 between a and b (row 0, v in
  // cell 0).
  const double w = (1.0 / 3.0 - 0.3) / 0.1;
  EXPECT_NEAR(img.at(3, 0).r, w * kColourA.r + (1 - w) * kColourB.r, 1e-6);
}

TEST(ZonePlate, TexelsFollowTheFormula) {
  // N = 8, texel (0, 0): centre offset (-3.5, -3.5), r^2 = 24.5, phase = pi / 8 * 24.5.
  const Image img = make_zone_plate_image(8);
  const double phase = std::numbers::pi / 8 * 24.5;
  EXPECT_NEAR(img.at(0, 0).r, 0.5 + 0.5 * std::cos(phase), 1e-7);  // float rounding of a value in [0, 1]
  EXPECT_NEAR(img.at(0, 0).r, 0.0096074, 1e-6);                    // = 1/2 - 1/2 cos(pi / 16), by hand
  // Texel (4, 4): offset (0.5, 0.5), r^2 = 0.5: nearly white.
  EXPECT_NEAR(img.at(4, 4).r, 0.5 + 0.5 * std::cos(std::numbers::pi / 16), 1e-7);
}

TEST(ZonePlate, IsSymmetricAndGrey) {
  const Image img = make_zone_plate_image(64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const Texel t = img.at(i, j);
      ASSERT_EQ(t, img.at(63 - i, j));
      ASSERT_EQ(t, img.at(j, i));
      ASSERT_EQ(t.r, t.g);
      ASSERT_EQ(t.r, t.b);
      ASSERT_GE(t.r, 0.0f);
      ASSERT_LE(t.r, 1.0f);
    }
}

TEST(ZonePlate, PhaseStepReachesButNeverPassesNyquist) {
  // Between horizontally adjacent texel centres x and x + 1 the phase grows by k (2x + 1). Nyquist is a
  // step of pi (half a cycle per texel). The largest step, at the border pair x = N/2 - 3/2, is
  // k (N - 2) = pi (1 - 2 / N): below pi, and within 2 pi / N of it.
  const int n = 256;
  const double k = kZonePlateKN / n;
  double largest = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double x = i + 0.5 - 0.5 * n;
    largest = std::max(largest, std::abs(k * ((x + 1) * (x + 1) - x * x)));
  }
  EXPECT_LT(largest, std::numbers::pi);
  EXPECT_GT(largest, std::numbers::pi * (1.0 - 2.0 / n) - 1e-12);
}

TEST(UvGrid, OneLinePerPeriodAndARampBetween) {
  const Image img = make_uv_grid_image(64, 8);
  // Row 3 is not a line row (lines at rows 0, 8, ...): line columns there are exactly 0, 8, ..., 56.
  for (int i = 0; i < 64; ++i) {
    const bool line = i % 8 == 0;
    EXPECT_EQ(img.at(i, 3) == Texel(1.0f), line) << "column " << i;
  }
  // Off the lines the ramp is the texel centre's uv.
  EXPECT_EQ(img.at(3, 5), Texel(3.5f / 64, 5.5f / 64, 0.25f, 1.0f));
}

TEST(UvGrid, UnalignedLinesStillOnePerPeriod) {
  // 10 texels, 3 lines: positions 0, 3.33, 6.67 texels -> columns 0, 3, 6.
  const Image img = make_uv_grid_image(10, 3);
  int lines = 0;
  for (int i = 0; i < 10; ++i)
    if (img.at(i, 1) == Texel(1.0f)) {
      ++lines;
      EXPECT_TRUE(i == 0 || i == 3 || i == 6) << "column " << i;
    }
  EXPECT_EQ(lines, 3);
}

}  // namespace
}  // namespace tt
