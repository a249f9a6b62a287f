// The second-order table: tent means against brute force for every kind of rectangle and wrap mode.
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "tests/texture/prefilter/sat_brute_force.h"
#include "texture/filters/sat_tent_filter.h"

namespace tt {
namespace {

TEST(TentTable, MatchesBruteForceOnRandomTents) {
  Image img = test::random_image(9, 7, 21);
  TentTable table(img);
  const Wrap wraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> centre(-30.0, 40.0), half(0.05, 25.0);
  for (Wrap wu : wraps)
    for (Wrap wv : wraps) {
      const WrapMode wrap{wu, wv};
      for (int k = 0; k < 150; ++k) {
        const double cx = centre(rng), cy = centre(rng), hx = half(rng), hy = half(rng);
        const glm::dvec4 got = table.tent_mean(cx, hx, cy, hy, wrap);
        const test::BruteResult want = test::brute_tent(img, wrap, cx, hx, cy, hy);
        for (int c = 0; c < 4; ++c)  // 1e-6 of the weighted texel mass, as for the first-order table; 1e-12 absolute
                                     // for filters wholly in black (true 0, double rounding of the mean)
          ASSERT_NEAR(got[c], want.mean[c], 1e-6 * want.mass[c] + 1e-12)
              << to_string(wu) << "," << to_string(wv) << " tent " << cx << "+-" << hx << " x " << cy << "+-" << hy;
      }
    }
}

// A tent wider than the texture on a repeating texture of 1000 periods: whole periods by coefficient.
TEST(TentTable, HugeTentOnRepeatIsTheMean) {
  Image img = test::random_image(5, 3, 2);
  TentTable table(img);
  const glm::dvec4 m = texel_mean(img);
  // The tent's weights per period vary by ~1/1000 across the texture; the mean of a random 5x3 differs
  // from any weighting by at most the spread (1) times that.
  const glm::dvec4 got = table.tent_mean(2.3, 5000.0, 1.1, 3000.0, {});
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], m[c], 2e-3);
}

TEST(SatTentFilter, ConstantTextureGivesTheConstantForAnyFootprint) {
  SatTentFilter f(make_texture(Image(12, 10, Texel(0.375f))), FilterOptions{});
  for (double s : {0.0, 0.01, 0.5, 3.0, 1e6})
    EXPECT_NEAR(f.lookup({{0.2, 0.6}, {s, 0.3 * s}, {0.1 * s, s}}, nullptr).b, 0.375, 1e-9);  // double sums
}

}  // namespace
}  // namespace tt
