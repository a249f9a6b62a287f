// The summed-area table: exact box means against brute force for every kind of rectangle and wrap mode,
// the storage chosen from the values, and why float32 sums are not used.
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "tests/texture/prefilter/sat_brute_force.h"
#include "texture/filters/sat_filter.h"
#include "texture/filters/sample.h"

namespace tt {
namespace {

Image quantised(int w, int h, double scale, unsigned seed) {
  Image img = test::random_image(w, h, seed);
  for (Texel& t : img.texels)
    for (int c = 0; c < 4; ++c) t[c] = float(std::round(t[c] * scale) / scale);
  return img;
}

const Wrap kWraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black};

// Random rectangles: inside, fractional, crossing edges, several periods wide, far from the texture.
void expect_boxes_match(const Image& img) {
  SummedAreaTable sat(img);
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> centre(-30.0, 40.0), half(0.01, 25.0);
  for (Wrap wu : kWraps)
    for (Wrap wv : kWraps) {
      const WrapMode wrap{wu, wv};
      for (int k = 0; k < 150; ++k) {
        const double cx = centre(rng), cy = centre(rng), hx = half(rng), hy = half(rng);
        const glm::dvec4 got = sat.box_mean(cx - hx, cx + hx, cy - hy, cy + hy, wrap);
        const test::BruteResult want = test::brute_box(img, wrap, cx - hx, cx + hx, cy - hy, cy + hy);
        for (int c = 0; c < 4; ++c)  // 1e-6 of the weighted texel mass (the bound asked for); 1e-12 absolute for
                                     // boxes wholly in black (true 0, double rounding of the mean)
          ASSERT_NEAR(got[c], want.mean[c], 1e-6 * want.mass[c] + 1e-12)
              << to_string(wu) << "," << to_string(wv) << " box " << cx << "+-" << hx << " x " << cy << "+-" << hy;
      }
    }
}

TEST(SummedAreaTable, FloatDataUsesDoubleAndMatchesBruteForce) {
  Image img = test::random_image(9, 7, 3);
  EXPECT_EQ(SummedAreaTable::choose_storage(img), SatStorage::Double);
  expect_boxes_match(img);
}

TEST(SummedAreaTable, EightBitLinearDataUsesExactUint32Sums) {
  Image img = quantised(9, 7, 255.0, 4);
  EXPECT_EQ(SummedAreaTable::choose_storage(img), SatStorage::Sum32);
  expect_boxes_match(img);
}

TEST(SummedAreaTable, SixteenBitLinearDataUsesExactUint64Sums) {
  Image img = quantised(9, 7, 65535.0, 5);
  EXPECT_EQ(SummedAreaTable::choose_storage(img), SatStorage::Sum64);
  expect_boxes_match(img);
}

// Integer sums are exact: an integer-aligned box of 8-bit data equals sum(k) / 255 / area to the last
// bit of the final division (1e-15 relative), however far into the table it sits.
TEST(SummedAreaTable, IntegerBoxesAreExact) {
  Image img = quantised(300, 200, 255.0, 6);
  SummedAreaTable sat(img);
  ASSERT_EQ(sat.storage(), SatStorage::Sum32);
  long long k = 0;
  for (int y = 197; y < 200; ++y)
    for (int x = 290; x < 300; ++x) k += std::lround(img.at(x, y).g * 255.0);
  const double want = double(k) / 255.0 / 30.0;
  EXPECT_NEAR(sat.box_mean(290, 300, 197, 200, {}).g, want, 1e-15 * want);
}

// A float32 table of raw values loses the small box at the far corner of a large texture: entries near
// 0.5 * 1024^2 = 5e5 carry absolute errors of ~0.03 (float eps 6e-8 times the running sum), which is
// several percent of a one-texel box. The double, mean-subtracted table keeps it to 1e-9.
TEST(SummedAreaTable, Float32SumsFailWhereDoubleHolds) {
  Image img = test::random_image(1024, 1024, 9);
  SummedAreaTable f32(img, SatStorage::Float32), f64(img, SatStorage::Double);
  double worst32 = 0.0, worst64 = 0.0;
  for (int k = 0; k < 16; ++k) {
    const int x = 1023 - k, y = 1023 - 2 * k;
    const double want = img.at(x, y).r;
    worst32 = std::max(worst32, std::abs(f32.box_mean(x, x + 1, y, y + 1, {}).r - want) / want);
    worst64 = std::max(worst64, std::abs(f64.box_mean(x, x + 1, y, y + 1, {}).r - want) / want);
  }
  EXPECT_GT(worst32, 1e-3);
  EXPECT_LT(worst64, 1e-9);
}

// Magnification: the minimum one-texel box over piecewise-constant texels is bilinear interpolation.
TEST(SatFilter, ZeroFootprintIsBilinear) {
  TexturePtr tex = make_texture(test::random_image(8, 8, 12));
  for (Wrap w : kWraps) {
    FilterOptions opt;
    opt.wrap = {w, w};
    SatFilter f(tex, opt);
    for (double u : {0.03, 0.31, 0.5, 0.77, 0.99}) {
      const Texel a = f.lookup({{u, 1 - u}, {0, 0}, {0, 0}}, nullptr);
      const Texel b = sample_bilinear(tex->base(), {u, 1 - u}, opt.wrap);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-6) << to_string(w) << " u " << u;  // float lerp
    }
  }
}

// Constant cost: the nodes read do not grow with the rectangle (3 segments per axis inside a period:
// the two fractional edge texels and the whole ones between; at most 6 per axis across wrap boundaries).
TEST(SatFilter, NodesReadDoNotGrowWithTheFootprint) {
  TexturePtr tex = make_texture(test::random_image(256, 256, 13));
  SatFilter f(tex, FilterOptions{});
  for (double side : {0.3, 1.0, 7.5, 33.3, 200.0}) {
    LookupStats st;
    f.lookup({{0.5, 0.5}, {side / 256, 0.0}, {0.0, side / 256}}, &st);
    EXPECT_LE(st.texels, 36) << side;
    EXPECT_GE(st.texels, 4) << side;
  }
  LookupStats huge;  // thousands of periods under repeat
  f.lookup({{0.1, 0.9}, {3000.3, 0.0}, {0.0, 4000.7}}, &huge);
  EXPECT_LE(huge.texels, 4 * 6 * 6);
}

TEST(SatFilter, MemoryIsTheNodeCountTimesTheSumWidth) {
  TexturePtr tex = make_texture(quantised(16, 16, 255.0, 1));
  SatFilter f(tex, FilterOptions{});
  EXPECT_EQ(f.bytes(), 17u * 17u * 4u * 4u);  // (W+1)(H+1) nodes, 4 channels of uint32
}

}  // namespace
}  // namespace tt
