// The checkerboard oracle: its point values, and its closed-form box filter against brute-force
// integration with an error bound derived for the integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "texture/image/checkerboard.h"

namespace tt {
namespace {

const glm::dvec3 kA(0.9, 0.5, 0.2), kB(0.1, 0.3, 0.7);

TEST(SquareWave, IntegralIsTheTriangleWave) {
  // S rises 0 -> 1 on [0, 1] and falls back on [1, 2]; the values are exact in binary.
  EXPECT_EQ(square_wave_integral(0.0), 0.0);
  EXPECT_EQ(square_wave_integral(0.5), 0.5);
  EXPECT_EQ(square_wave_integral(1.0), 1.0);
  EXPECT_EQ(square_wave_integral(1.5), 0.5);
  EXPECT_EQ(square_wave_integral(2.0), 0.0);
  EXPECT_EQ(square_wave_integral(7.25), 0.75);  // 7.25 mod 2 = 1.25 -> 1 - 0.25
  // s = -1 on [-1, 0), so the integral from 0 down to -0.5 is +0.5.
  EXPECT_EQ(square_wave_integral(-0.5), 0.5);
  EXPECT_EQ(square_wave(-0.5), -1.0);
  EXPECT_EQ(square_wave(0.0), 1.0);
  EXPECT_EQ(square_wave(1.0), -1.0);
}

TEST(SquareWave, MeanOverWholePeriodsIsZero) {
  EXPECT_NEAR(square_wave_mean(0.3, 4.3), 0.0, 1e-15);  // two periods, any phase
  EXPECT_NEAR(square_wave_mean(-10.7, -2.7), 0.0, 1e-15);
  EXPECT_EQ(square_wave_mean(0.0, 1.0), 1.0);   // one even cell
  EXPECT_EQ(square_wave_mean(1.0, 2.0), -1.0);  // one odd cell
  EXPECT_EQ(square_wave_mean(0.5, 1.5), 0.0);   // half of each
}

TEST(Checkerboard, PointValuesAlternateByCell) {
  const Checkerboard c(4, kA, kB);
  EXPECT_EQ(c.value({0.1, 0.1}), kA);   // cell (0, 0)
  EXPECT_EQ(c.value({0.3, 0.1}), kB);   // cell (1, 0)
  EXPECT_EQ(c.value({0.3, 0.3}), kA);   // cell (1, 1)
  EXPECT_EQ(c.value({-0.1, 0.1}), kB);  // cell (-1, 0)
  EXPECT_EQ(c.value({1.1, 2.1}), kA);   // cell (4, 8): period 2 / checks
}

TEST(Checkerboard, BoxOfWholeCellsIsTheirAverage) {
  const Checkerboard c(4, kA, kB);
  // [0, 0.75] x [0, 0.25]: cells a, b, a -> (2a + b) / 3.
  const glm::dvec3 m = c.box_mean({0.0, 0.0}, {0.75, 0.25});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[k], (2 * kA[k] + kB[k]) / 3, 1e-15);
}

TEST(Checkerboard, DegenerateFootprintsStayFinite) {
  const Checkerboard c(8, kA, kB);
  // Zero J: the point value, exactly.
  EXPECT_EQ(c.box_filtered({{0.01, 0.01}, {0, 0}, {0, 0}}), kA);
  EXPECT_EQ(c.box_filtered({{0.2, 0.01}, {0, 0}, {0, 0}}), kB);  // cell (1, 0)
  // Infinite or NaN J: the limit of ever larger boxes, the mean of the colours.
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const glm::dvec3 mean = 0.5 * (kA + kB);
  EXPECT_EQ(c.box_filtered({{0.3, 0.3}, {inf, 0}, {0, 0}}), mean);
  EXPECT_EQ(c.box_filtered({{0.3, 0.3}, {nan, 0}, {0, nan}}), mean);
  EXPECT_EQ(c.box_filtered({{inf, 0.3}, {0, 0}, {0, 0}}), mean);
  // NaN uv reads as 0: cell (0, 0).
  EXPECT_EQ(c.box_filtered({{nan, nan}, {0, 0}, {0, 0}}), kA);
}

// Brute force: the midpoint rule on an n x n grid over the box. The checkerboard is constant except on
// the lines x = k, y = k (check units), so only grid cells crossed by a line can be wrong, each by at most
// |a - b| times its area. A vertical line crosses n cells of area (w h) / n^2, so with L_u vertical and
// L_v horizontal lines in the box the error of the mean is at most |a - b| (L_u + L_v) / n.
glm::dvec3 brute_force_mean(const Checkerboard& c, glm::dvec2 lo, glm::dvec2 hi, int n) {
  glm::dvec3 sum(0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      sum += c.value({lo.x + (hi.x - lo.x) * (i + 0.5) / n, lo.y + (hi.y - lo.y) * (j + 0.5) / n});
  return sum / double(n * n);
}

double lines_in(double lo, double hi, int checks) { return std::floor(hi * checks) - std::ceil(lo * checks) + 1; }

TEST(Checkerboard, BoxFilterMatchesBruteForceIntegration) {
  const Checkerboard c(8, kA, kB);
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> centre(-3.0, 3.0), logsize(std::log(0.01), std::log(2.0));
  const int n = 1000;
  for (int trial = 0; trial < 12; ++trial) {
    const glm::dvec2 uv(centre(rng), centre(rng));
    // A sheared footprint: box_filtered must use its bounding box, half extents (|dx| + |dy|) / 2.
    const glm::dvec2 dx(std::exp(logsize(rng)), 0.3 * std::exp(logsize(rng)));
    const glm::dvec2 dy(-0.2 * std::exp(logsize(rng)), std::exp(logsize(rng)));
    const glm::dvec2 half(0.5 * (std::abs(dx.x) + std::abs(dy.x)), 0.5 * (std::abs(dx.y) + std::abs(dy.y)));
    const glm::dvec3 exact = c.box_filtered({uv, dx, dy});
    const glm::dvec3 brute = brute_force_mean(c, uv - half, uv + half, n);
    const double lines = lines_in(uv.x - half.x, uv.x + half.x, 8) + lines_in(uv.y - half.y, uv.y + half.y, 8);
    for (int k = 0; k < 3; ++k) {
      const double bound = std::abs(kA[k] - kB[k]) * lines / n + 1e-12;  // + rounding of the sums
      EXPECT_NEAR(exact[k], brute[k], bound) << "trial " << trial << " channel " << k;
    }
  }
}

TEST(Checkerboard, FarFromTheOriginStaysAccurate) {
  // At u ~ 1e5 the reduction to [0, 2) keeps the width exact; the result must match the same box near 0
  // shifted by a whole number of periods (2 / checks = 0.25): u = 100000 is 400000 periods.
  const Checkerboard c(8, kA, kB);
  const glm::dvec3 near = c.box_mean({0.01, 0.02}, {0.07, 0.09});
  const glm::dvec3 far = c.box_mean({100000.01, 0.02}, {100000.07, 0.09});
  // 1e5 in double has ulp ~1.5e-11; the box is 0.06 wide, so the relative width error is ~1e-9.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(far[k], near[k], 1e-8);
}

}  // namespace
}  // namespace tt
