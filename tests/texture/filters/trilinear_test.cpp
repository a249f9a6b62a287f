// Level selection and blending: the seed's 40-pixel example, continuity at every level boundary, and the
// degenerate footprints (zero, enormous, NaN, inf).
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/basic_filters.h"
#include "texture/filters/filter_registry.h"
#include "texture/core/lod.h"
#include "texture/core/texel_layout.h"
#include "texture/filters/sample.h"

namespace tt {
namespace {

// An isotropic footprint `texels_per_pixel` level-0 texels wide on a square texture of size n:
// J = I * texels_per_pixel / n (so its lod is log2(texels_per_pixel)).
Footprint iso(glm::dvec2 uv, double texels_per_pixel, int n) {
  double d = texels_per_pixel / n;
  return {uv, {d, 0.0}, {0.0, d}};
}

TEST(Lod, TextureOf256SeenIn40PixelsBlends64And32) {
  auto tex = make_texture(test::random_image(256, 256));
  TrilinearFilter f(tex, {});
  Footprint fp{{0.3, 0.6}, {1.0 / 40.0, 0.0}, {0.0, 1.0 / 40.0}};
  LookupStats s;
  f.lookup(fp, &s);
  EXPECT_NEAR(s.lod, std::log2(256.0 / 40.0), 1e-12);
  EXPECT_NEAR(s.lod, 2.678, 5e-4);
  ASSERT_EQ(s.levels.size(), 2u);
  EXPECT_EQ(s.levels[0].level, 2);  // 64 x 64
  EXPECT_EQ(s.levels[1].level, 3);  // 32 x 32
  EXPECT_NEAR(s.levels[1].weight, 0.678, 5e-4);
  EXPECT_EQ(tex->pyramid().level(2).width, 64);
  EXPECT_EQ(tex->pyramid().level(3).width, 32);
}

TEST(Lod, WidthIsTheLongerAxisInTexelsOfEachDimension) {
  // 512 x 128 texture: du = 1/512 is one texel, dv = 4/128 is four texels -> width 4, lod 2.
  Footprint fp{{0.5, 0.5}, {1.0 / 512, 0.0}, {0.0, 4.0 / 128}};
  EXPECT_DOUBLE_EQ(footprint_width_texels(fp, 512, 128), 4.0);
  EXPECT_DOUBLE_EQ(lod_from_width(4.0), 2.0);
}

TEST(Lod, FromTheSquaredWidthIsLog2OfTheWidth) {
  // log2(w^2) / 2 against log2(sqrt(w^2)): each side rounds a few times (dot, sqrt, log2), so they agree to
  // a few ulp of the lod's magnitude; 1e-14 absolute for |lod| <= 40 is ~50 ulp. Degenerate widths must
  // select the same level: 0 -> -inf, NaN -> +inf, infinite -> +inf.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> e(-20.0, 20.0), angle(0.0, 6.283185307179586);
  for (int i = 0; i < 2000; ++i) {
    const double la = std::exp2(e(rng)), lb = std::exp2(e(rng)), ta = angle(rng), tb = angle(rng);
    Footprint fp{{0.3, 0.7},
                 {la * std::cos(ta) / 256, la * std::sin(ta) / 64},
                 {lb * std::cos(tb) / 256, lb * std::sin(tb) / 64}};
    EXPECT_NEAR(footprint_lod(fp, 256, 64), lod_from_width(footprint_width_texels(fp, 256, 64)), 1e-14);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(footprint_lod({{0, 0}, {0, 0}, {0, 0}}, 64, 64), -inf);
  EXPECT_EQ(footprint_lod({{0, 0}, {nan, 0}, {0, 0}}, 64, 64), inf);
  EXPECT_EQ(footprint_lod({{0, 0}, {0, 0}, {0, inf}}, 64, 64), inf);
  EXPECT_EQ(footprint_lod({{0.5, 0.5}, {1.0 / 512, 0.0}, {0.0, 4.0 / 128}}, 512, 128), 2.0);
}

TEST(Lod, Log2NormalIsWithinItsRoundingBudgetOfLog2) {
  // lod.h's log2_normal, x = 2^e m, in units of 2^-52: r = fl(m fl(1 / c)) - 1 carries two roundings of a
  // value near 1 (the subtraction is exact), at most 1.004, which log2(1 + r) scales by at most
  // 1 / ((1 - 2^-8) ln 2) < 1.455: 1.46; the table's log2 c adds half an ulp of a value <= 1: 0.25; the
  // series' truncation (r^8 / (8 ln 2) < 2^-66) and the roundings inside r p (|r p| < 0.006) are below
  // 2^-5 of a unit; the two final sums add half an ulp of |log2 c + e| <= |log2 x| + 1 and of |log2 x|,
  // and std::log2, the reference, up to an ulp of |log2 x|. In all below 2.2 + 2 |log2 x|, which is
  // below 2.2 (|log2 x| + 1): 2^-50 (|log2 x| + 1) is 1.8 times that. Powers of two are exact.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> e(-1000.0, 1000.0), near(-1.0, 2.0);
  double worst = 0.0;
  auto check = [&](double x) {
    const double exact = std::log2(x);
    const double err = std::abs(log2_normal(x) - exact) / (std::abs(exact) + 1.0);
    worst = std::max(worst, err);
    ASSERT_LE(err, 0x1p-50) << x;
  };
  for (int i = 0; i < 100000; ++i) check(std::exp2(e(rng)));
  for (int i = 0; i < 200000; ++i) check(std::exp2(near(rng)));  // |log2 x| small: the tightest part
  for (int k = -1020; k <= 1020; ++k) ASSERT_EQ(log2_normal(std::ldexp(1.0, k)), double(k));
  // Either side of every table point's boundary (m = 1 + (2j + 1) / 256) and of 1 and 2.
  for (int j = 0; j < 128; ++j) {
    const double edge = 1.0 + (2 * j + 1) / 256.0;
    for (double x : {std::nextafter(edge, 0.0), edge, std::nextafter(edge, 2.0)}) check(x);
  }
  for (double x : {std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), std::nextafter(2.0, 0.0)}) check(x);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Lod, Log2AnyTakesTheTableForNormalsAndLibmForTheRest) {
  for (double x : {1.0, 3.7, 1e-300, 1e300, std::numeric_limits<double>::min(), std::numeric_limits<double>::max()})
    EXPECT_EQ(log2_any(x), log2_normal(x)) << x;
  const double rest[] = {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e-310,
                         std::numeric_limits<double>::infinity()};
  for (double x : rest) EXPECT_EQ(log2_any(x), std::log2(x)) << x;
  EXPECT_TRUE(std::isnan(log2_any(std::nan(""))));
  EXPECT_TRUE(std::isnan(log2_any(-1.0)));
}

TEST(Trilinear, FastPathGivesTheGeneralPathsBits) {
  // Float32 levels under repeat, clamp and mirror wrap (either axis; black takes the general path) take a
  // path of their own unless statistics are asked for; both must give the same bits (the same operations
  // in the same order), in both layouts, including footprints of
  // zero, huge and NaN width, uv far outside [0, 1], the coordinates whose reduction lands on 0 or 1
  // (-1e-20 reduces to exactly 1: the fast path's address tables must reach x0 + 1 = W there), and
  // infinite and NaN ones (reduced to 1, 0 and 0 on every axis that is not black).
  TexturePtr tex = make_texture(test::random_image(67, 45, 11));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uv(-3.0, 3.0), e(-12.0, 4.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double edges[] = {-1e-20, -0.0,    0.0, 1.0,  -1.0,        2.0, std::nextafter(1.0, 0.0),
                          1e-300, -1e-300, inf, -inf, std::nan("")};
  constexpr int kEdges = std::size(edges);
  for (TexelLayout layout : {TexelLayout::RowMajor, TexelLayout::Tiled})
    for (const WrapMode wrap : {WrapMode{Wrap::Repeat, Wrap::Repeat}, WrapMode{Wrap::Clamp, Wrap::Clamp},
                                WrapMode{Wrap::Mirror, Wrap::Mirror}, WrapMode{Wrap::Repeat, Wrap::Clamp},
                                WrapMode{Wrap::Mirror, Wrap::Repeat}}) {
      FilterOptions o;
      o.texel_layout = layout;
      o.wrap = wrap;
      TrilinearFilter f(tex, o);
      for (int i = 0; i < 3000; ++i) {
        const double w = i % 100 == 0 ? 0.0 : i % 100 == 1 ? 1e300 : i % 100 == 2 ? std::nan("") : std::exp2(e(rng));
        Footprint fp{{uv(rng), uv(rng)}, {w, 0.3 * w}, {-0.2 * w, 0.7 * w}};
        if (i < kEdges * kEdges) fp.uv = {edges[i % kEdges], edges[i / kEdges]};
        LookupStats st;
        const Texel general = f.lookup(fp, &st), fast = f.lookup(fp, nullptr);
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(std::memcmp(&general[c], &fast[c], sizeof(float)), 0)
              << i << " " << c << " wrap " << int(wrap.u) << "," << int(wrap.v);
      }
    }
}

TEST(Bilinear, FastPathGivesTheGeneralPathsBits) {
  // The same for bilinear on level 0 (the general path: statistics asked for), every wrap mode but black
  // (whose fast path does not exist), mirror with clamp as well, infinite coordinates included.
  TexturePtr tex = make_texture(test::random_image(37, 23, 17));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uv(-3.0, 3.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double edges[] = {-1e-20, -0.0,         0.0, 1.0,  -1.0, 2.0, std::nextafter(1.0, 0.0),
                          1e300,  std::nan(""), inf, -inf, 1e308};
  constexpr int kEdges = std::size(edges);
  for (Wrap wrap : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror}) {
    FilterOptions o;
    o.wrap = {wrap, wrap == Wrap::Mirror ? Wrap::Clamp : wrap};
    auto f = make_filter("bilinear", tex, o);
    for (int i = 0; i < 3000; ++i) {
      Footprint fp{{uv(rng), uv(rng)}, {0.0, 0.0}, {0.0, 0.0}};
      if (i < kEdges * kEdges) fp.uv = {edges[i % kEdges], edges[i / kEdges]};
      LookupStats st;
      const Texel general = f->lookup(fp, &st), fast = f->lookup(fp, nullptr);
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(std::memcmp(&general[c], &fast[c], sizeof(float)), 0) << i << " " << c << " wrap " << int(wrap);
    }
  }
}

TEST(Trilinear, BlendsBetweenLevelZeroAndOne) {
  // pbrt-v4 returns level 0 alone for lod < 1. Here lod 0.5 must be the midpoint of levels 0 and 1.
  auto tex = make_texture(test::random_image(64, 64, 3));
  TrilinearFilter tri(tex, {});
  const glm::dvec2 uv{0.37, 0.71};
  const WrapMode wrap;
  Texel l0 = sample_bilinear(tex->pyramid().level(0), uv, wrap);
  Texel l1 = sample_bilinear(tex->pyramid().level(1), uv, wrap);
  LookupStats s;
  Texel mid = tri.lookup(iso(uv, std::exp2(0.5), 64), &s);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(mid[c], 0.5f * (l0[c] + l1[c]), 1e-6f);
  ASSERT_EQ(s.levels.size(), 2u);
  EXPECT_NEAR(s.levels[1].weight, 0.5, 1e-12);
  // And the difference is real: l0 and l1 differ at this uv, so a level-0-only answer would fail above.
  EXPECT_GT(std::abs(l0.r - l1.r) + std::abs(l0.g - l1.g), 1e-3f);
}

TEST(Trilinear, ContinuousAcrossEveryLevelBoundary) {
  // At each integer lod k the result from just below equals the one from just above: the blend weight
  // runs 0 -> 1 on [k-1, k] and the coarse level of one interval is the fine level of the next.
  auto tex = make_texture(test::random_image(128, 128, 5));
  TrilinearFilter tri(tex, {});
  const glm::dvec2 uv{0.123, 0.456};
  for (int k = 0; k <= 7; ++k) {
    const double eps = 1e-9;
    Texel below = tri.at_lod(uv, k - eps, nullptr), above = tri.at_lod(uv, k + eps, nullptr);
    // A lod step of 2e-9 moves the blend by 2e-9 of a level difference (< 1): far below float precision.
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(below[c], above[c], 1e-6f) << "lod " << k;
  }
}

TEST(Trilinear, MagnificationIsBilinearAtLevelZero) {
  auto tex = make_texture(test::random_image(32, 32, 9));
  TrilinearFilter tri(tex, {});
  BilinearFilter bil(tex, {});
  for (double d : {0.0, 1e-30, 1e-6, 0.5 / 32}) {
    Footprint fp{{0.61, 0.29}, {d, 0.0}, {0.0, d}};
    Texel a = tri.lookup(fp, nullptr), b = bil.lookup(fp, nullptr);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(a[c], b[c]) << "d = " << d;
  }
}

TEST(Trilinear, BeyondTheCoarsestLevelIsTheMean) {
  auto img = test::random_image(16, 8, 11);
  const glm::dvec4 mean = texel_mean(img);
  auto tex = make_texture(std::move(img));
  TrilinearFilter tri(tex, {});
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (double d : {1.0, 1e3, 1e30, inf, nan}) {
    Footprint fp{{0.2, 0.9}, {d, 0.0}, {0.0, 0.0}};
    Texel t = tri.lookup(fp, nullptr);
    // The 1 x 1 level is the exact mean up to float rounding of 128 texels (~1e-7 relative).
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(t[c], mean[c], 1e-6) << "d = " << d;
  }
}

TEST(Trilinear, NonFiniteUvGivesAFiniteColour) {
  auto tex = make_texture(test::random_image(8, 8, 2));
  TrilinearFilter tri(tex, {});
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (double u : {nan, inf, -inf, 1e300, -1e300}) {
    Texel t = tri.lookup({{u, 0.5}, {0.01, 0.0}, {0.0, 0.01}}, nullptr);
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(t[c])) << "u = " << u;
  }
}

TEST(MipNearest, PicksTheNearestLevel) {
  auto tex = make_texture(test::random_image(64, 64, 4));
  MipNearestFilter f(tex, {});
  for (auto [lod, expect] : {std::pair{-3.0, 0}, {0.49, 0}, {0.51, 1}, {2.5, 3}, {5.7, 6}, {40.0, 6}}) {
    LookupStats s;
    f.lookup(iso({0.5, 0.5}, std::exp2(lod), 64), &s);
    ASSERT_EQ(s.levels.size(), 1u);
    EXPECT_EQ(s.levels[0].level, expect) << "lod " << lod;
  }
}

TEST(BlendLevels, ClampsAtBothEnds) {
  EXPECT_EQ(blend_levels(-1.0, 9).fine, 0);
  EXPECT_EQ(blend_levels(-1.0, 9).t, 0.0);
  EXPECT_EQ(blend_levels(8.0, 9).fine, 8);
  EXPECT_EQ(blend_levels(8.0, 9).t, 0.0);
  EXPECT_EQ(blend_levels(std::nan(""), 9).fine, 0);
  LevelBlend b = blend_levels(7.25, 9);
  EXPECT_EQ(b.fine, 7);
  EXPECT_EQ(b.coarse, 8);
  EXPECT_DOUBLE_EQ(b.t, 0.25);
}

}  // namespace
}  // namespace tt
