// Wrap modes and the two reconstruction kernels.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/sample.h"

namespace tt {
namespace {

TEST(Wrap, IndexMapping) {
  // n = 4: repeat ... 2 3 | 0 1 2 3 | 0 1;  mirror ... 1 0 | 0 1 2 3 | 3 2;  clamp ... 0 0 | ... | 3 3
  const int64_t idx[] = {-5, -2, -1, 0, 3, 4, 5, 9};
  const int64_t rep[] = {3, 2, 3, 0, 3, 0, 1, 1};
  const int64_t mir[] = {3, 1, 0, 0, 3, 3, 2, 1};
  const int64_t clp[] = {0, 0, 0, 0, 3, 3, 3, 3};
  const int64_t blk[] = {-1, -1, -1, 0, 3, -1, -1, -1};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(wrap_index(idx[k], 4, Wrap::Repeat), rep[k]) << idx[k];
    EXPECT_EQ(wrap_index(idx[k], 4, Wrap::Mirror), mir[k]) << idx[k];
    EXPECT_EQ(wrap_index(idx[k], 4, Wrap::Clamp), clp[k]) << idx[k];
    EXPECT_EQ(wrap_index(idx[k], 4, Wrap::Black), blk[k]) << idx[k];
  }
}

// floor_exact must be std::floor bit for bit (reduce_coordinate's results feed filters whose row/tiled and
// scalar/SIMD agreement is tested bit for bit): every edge of its fast range and random values across it.
TEST(Wrap, FloorExactIsStdFloor) {
  const double big = 4503599627370496.0;  // 2^52
  std::vector<double> xs = {0.0,
                            -0.0,
                            1e-300,
                            -1e-300,
                            5e-324,
                            -5e-324,
                            0.5,
                            -0.5,
                            1.0,
                            -1.0,
                            1.5,
                            -1.5,
                            std::nextafter(1.0, 0.0),
                            -std::nextafter(1.0, 0.0),
                            big - 0.5,
                            -(big - 0.5),
                            big,
                            -big,
                            big + 1.0,
                            -(big + 1.0),
                            1e300,
                            -1e300,
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100000; ++i) {
    const double m = std::ldexp(std::uniform_real_distribution<double>(-1.0, 1.0)(rng), int(rng() % 60) - 4);
    xs.push_back(m);
  }
  for (double x : xs) EXPECT_EQ(std::bit_cast<uint64_t>(floor_exact(x)), std::bit_cast<uint64_t>(std::floor(x))) << x;
  EXPECT_TRUE(std::isnan(floor_exact(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Wrap, ParseAndName) {
  for (Wrap w : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black}) EXPECT_EQ(parse_wrap(to_string(w)), w);
  EXPECT_FALSE(parse_wrap("periodic").has_value());
}

TEST(Wrap, ReducedCoordinatesReadTheSameTexels) {
  // Reduction must not change which texel a coordinate reads. The coordinates avoid exact texel edges
  // (u * 5 integer), where u - floor(u) can round across the edge by one ulp.
  Image img = test::random_image(5, 3, 8);
  for (Wrap w : {Wrap::Repeat, Wrap::Mirror, Wrap::Clamp, Wrap::Black})
    for (double u : {-7.3, -2.05, -1.5, -0.3, 0.1, 0.99, 1.23, 2.7, 13.1}) {
      WrapMode m{w, w};
      double x = u * 5;
      Texel direct = img.fetch(int64_t(std::floor(x)), 1, m);
      Texel reduced = sample_nearest(img, {u, 0.5}, m);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(direct[c], reduced[c]) << to_string(w) << " u=" << u;
    }
}

TEST(Wrap, HugeCoordinatesStayFinite) {
  Image img = test::random_image(4, 4, 1);
  for (Wrap w : {Wrap::Repeat, Wrap::Mirror, Wrap::Clamp, Wrap::Black})
    for (double u : {1e300, -1e300, std::numeric_limits<double>::infinity(), std::nan("")}) {
      Texel t = sample_bilinear(img, {u, u}, {w, w});
      for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(t[c]));
    }
}

TEST(Bilinear, TexelCentresReturnTheTexel) {
  Image img = test::random_image(7, 5, 6);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      Texel t = sample_bilinear(img, {(x + 0.5) / 7, (y + 0.5) / 5}, {});
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(t[c], img.at(x, y)[c], 1e-6f);
    }
}

TEST(Bilinear, HalfwayBetweenCentresIsTheAverage) {
  Image img(2, 1);
  img.at(0, 0) = Texel(0.0f);
  img.at(1, 0) = Texel(1.0f);
  // u = 0.5 lies halfway between the centres 0.25 and 0.75.
  EXPECT_NEAR(sample_bilinear(img, {0.5, 0.5}, {}).r, 0.5f, 1e-7f);
  // At u = 0 the repeat neighbour is texel 1 (u = -0.25), clamp's is texel 0 itself.
  EXPECT_NEAR(sample_bilinear(img, {0.0, 0.5}, {Wrap::Repeat, Wrap::Repeat}).r, 0.5f, 1e-7f);
  EXPECT_NEAR(sample_bilinear(img, {0.0, 0.5}, {Wrap::Clamp, Wrap::Clamp}).r, 0.0f, 1e-7f);
  EXPECT_NEAR(sample_bilinear(img, {0.0, 0.5}, {Wrap::Black, Wrap::Black}).r, 0.0f, 1e-7f);
  // Black fades alpha too: at u = 1 half the weight is outside.
  Image white(2, 1, Texel(1.0f));
  EXPECT_NEAR(sample_bilinear(white, {1.0, 0.5}, {Wrap::Black, Wrap::Clamp}).a, 0.5f, 1e-7f);
}

}  // namespace
}  // namespace tt
