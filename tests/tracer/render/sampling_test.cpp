// Pixel sample positions (tracer/render/sampling.h): stratified, jittered inside their strata, the same bits
// from the per-call, the per-render and the lanes interfaces, and the stratum centres of centred sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <climits>
#include <cstdint>
#include <random>
#include <set>

#include "tests/support/simd_env.h"
#include "tracer/packets/ray_lanes.h"
#include "tracer/render/sampling.h"

namespace tt {
namespace {

// The cell (column, row) of an n x n grid a position in [0, 1)^2 falls in.
std::pair<int, int> cell(glm::dvec2 p, int n) { return {int(std::floor(p.x * n)), int(std::floor(p.y * n))}; }

TEST(Sampling, SquareCountsPutOneJitteredSampleInEachCellAndCentresAtTheCellCentres) {
  for (int n : {1, 2, 4, 8}) {
    const int spp = n * n;
    const PixelSampler sampler(7, spp);
    std::set<std::pair<int, int>> cells, centres;
    for (int s = 0; s < spp; ++s) {
      const glm::dvec2 p = sampler.pixel(3, 5, s), c = sampler.pixel_centre(3, 5, s);
      EXPECT_EQ(p, pixel_sample(7, 3, 5, s, spp)) << "the two interfaces must give the same bits";
      EXPECT_EQ(cell(p, n), cell(c, n)) << "the centre is the centre of the sample's own stratum";
      cells.insert(cell(p, n));
      // Exactly (i + 1/2) / n: the arithmetic is exact for these n (powers of two).
      EXPECT_EQ(c.x * n - std::floor(c.x * n), 0.5);
      EXPECT_EQ(c.y * n - std::floor(c.y * n), 0.5);
      centres.insert(cell(c, n));
    }
    EXPECT_EQ(int(cells.size()), spp) << n;
    EXPECT_EQ(int(centres.size()), spp) << n;
  }
}

TEST(Sampling, OtherCountsAreLatinHypercubesWithCentresOnTheStrata) {
  for (int spp : {2, 3, 5, 7}) {
    const PixelSampler sampler(11, spp);
    std::set<int> cols, rows, centre_cols, centre_rows;
    for (int s = 0; s < spp; ++s) {
      const glm::dvec2 p = sampler.pixel(2, 9, s), c = sampler.pixel_centre(2, 9, s);
      cols.insert(int(p.x * spp));
      rows.insert(int(p.y * spp));
      centre_cols.insert(int(c.x * spp));
      centre_rows.insert(int(c.y * spp));
      EXPECT_NEAR(c.x * spp - std::floor(c.x * spp), 0.5, 1e-12);  // (k + 1/2) / spp, rounded once
      EXPECT_NEAR(c.y * spp - std::floor(c.y * spp), 0.5, 1e-12);
      EXPECT_EQ(int(p.x * spp), int(c.x * spp));  // same column and row as the jittered sample
      EXPECT_EQ(int(p.y * spp), int(c.y * spp));
    }
    EXPECT_EQ(int(cols.size()), spp);
    EXPECT_EQ(int(rows.size()), spp);
    EXPECT_EQ(centre_cols, cols);
    EXPECT_EQ(centre_rows, rows);
  }
}

TEST(Sampling, OneSampleIsCentredAtThePixelCentreAndJitteredAnywhere) {
  const PixelSampler sampler(0, 1);
  EXPECT_EQ(sampler.pixel_centre(10, 20, 0), glm::dvec2(0.5));
  // Jittered single samples spread over the whole pixel: over many pixels both halves of each axis occur.
  int left = 0, low = 0;
  for (int x = 0; x < 200; ++x) {
    const glm::dvec2 p = sampler.pixel(x, 0, 0);
    ASSERT_GE(std::min(p.x, p.y), 0.0);
    ASSERT_LT(std::max(p.x, p.y), 1.0);
    left += p.x < 0.5;
    low += p.y < 0.5;
  }
  // Binomial(200, 1/2): 60..140 holds with probability 1 - 1e-8; the hash is fixed, so this cannot flake.
  EXPECT_GT(left, 60);
  EXPECT_LT(left, 140);
  EXPECT_GT(low, 60);
  EXPECT_LT(low, 140);
}

// pixel_lanes against pixel() lane by lane, bit for bit (at one sample a pixel the vector hash of
// lane_kernels.h, whose 64-bit multiplies and exact integer-to-double conversion must repeat SampleRng's),
// for seeds with high bits set, coordinates up to INT_MAX (their uint32 casts fill the key's halves) and
// every lane count.
TEST(Sampling, PixelLanesArePixelLaneByLane) {
  TT_SKIP_IF_SIMD_ENV_UNSUPPORTED();
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coord(0, INT_MAX), small(0, 4000);
  for (uint64_t seed : {uint64_t(0), uint64_t(7), uint64_t(0x8000000000000005ull), uint64_t(rng())}) {
    for (int spp : {1, 4, 3}) {
      const PixelSampler sampler(seed, spp);
      for (int round = 0; round < 300; ++round) {
        const int n = 1 + round % kLanes, s = round % spp;
        int x[kLanes], y[kLanes];
        for (int i = 0; i < n; ++i) {
          x[i] = round % 2 ? coord(rng) : small(rng);
          y[i] = round % 3 ? coord(rng) : small(rng);
        }
        double px[kLanes], py[kLanes];
        sampler.pixel_lanes(x, y, n, s, px, py);
        for (int i = 0; i < n; ++i) {
          const glm::dvec2 one = sampler.pixel(x[i], y[i], s);
          ASSERT_EQ(std::bit_cast<uint64_t>(one.x), std::bit_cast<uint64_t>(px[i])) << "lane " << i << " of " << n;
          ASSERT_EQ(std::bit_cast<uint64_t>(one.y), std::bit_cast<uint64_t>(py[i])) << "lane " << i << " of " << n;
        }
      }
    }
  }
}

}  // namespace
}  // namespace tt
