// The GPU-style anisotropic filter: probe count and level from the singular values of J.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/aniso_filter.h"
#include "texture/core/cache_lines.h"
#include "texture/core/footprint_axes.h"

namespace tt {
namespace {

TexturePtr texture64() { return make_texture(test::random_image(64, 64, 11)); }

TEST(FootprintAxes, SingularValuesOfARotatedScaleAreTheScales) {
  // J = R(0.7) * diag(8, 2) / 64: in texels the axes are 8 and 2, the major along angle 0.7.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Footprint fp{{0.5, 0.5}, {8 * c / 64, 8 * s / 64}, {-2 * s / 64, 2 * c / 64}};
  FootprintAxes ax = footprint_axes(fp, 64, 64);
  EXPECT_NEAR(ax.major, 8.0, 1e-12);  // closed-form 2x2 SVD in double: ~1e-15 relative
  EXPECT_NEAR(ax.minor, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(ax.major_dir.x * c + ax.major_dir.y * s), 1.0, 1e-12);
}

TEST(FootprintAxes, ShearedNeedleHasATinyMinorAxis) {
  // Two edges of 8 texels, nearly parallel: the parallelogram edge ratio is 1, its area 8 * 0.01.
  Footprint fp{{0.5, 0.5}, {8.0 / 64, 0.0}, {8.0 / 64, 0.01 / 64}};
  FootprintAxes ax = footprint_axes(fp, 64, 64);
  EXPECT_NEAR(ax.major * ax.minor, 8 * 0.01, 1e-12);  // s1 * s2 = |det M|
  EXPECT_NEAR(ax.major, std::sqrt(128.0), 1e-3);      // the diagonal of the (degenerate) parallelogram
}

TEST(Aniso, FastProbeSumsGiveTheGeneralPathsBits) {
  // Float32 levels under repeat, clamp and mirror wrap sum the probes on a path of their own; counting mode
  // takes the general one (every read through note_read). Both must give the same bits, in both layouts
  // and those wraps (mixed too), for footprints of every ratio up to past the clamp, at probe points far
  // outside [0, 1], at ones that reduce to 0 or 1, and at infinite and NaN centres.
  TexturePtr tex = make_texture(test::random_image(67, 45, 13));
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> uv(-3.0, 3.0), e(-8.0, 2.0), turn(0.0, 6.283185307179586), ratio(1.0, 24.0);
  for (TexelLayout layout : {TexelLayout::RowMajor, TexelLayout::Tiled})
    for (const WrapMode wrap : {WrapMode{Wrap::Repeat, Wrap::Repeat}, WrapMode{Wrap::Clamp, Wrap::Clamp},
                                WrapMode{Wrap::Mirror, Wrap::Mirror}, WrapMode{Wrap::Clamp, Wrap::Mirror},
                                WrapMode{Wrap::Repeat, Wrap::Mirror}}) {
      FilterOptions o;
      o.texel_layout = layout;
      o.wrap = wrap;
      AnisoFilter f(tex, o);
      for (int i = 0; i < 3000; ++i) {
        const double minor = std::exp2(e(rng)), major = minor * ratio(rng), a = turn(rng);
        Footprint fp{{uv(rng), uv(rng)},
                     {major * std::cos(a), major * std::sin(a)},
                     {-minor * std::sin(a), minor * std::cos(a)}};
        if (i % 50 == 0) fp.uv = {-1e-20, 1.0};
        if (i % 50 == 1) fp.uv = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
        if (i % 50 == 2) fp.uv = {0.25, std::nan("")};
        const Texel fast = f.lookup(fp, nullptr);
        Texel general;
        {
          CacheLineCounter counting;
          general = f.lookup(fp, nullptr);
        }
        for (int c = 0; c < 4; ++c) ASSERT_EQ(std::memcmp(&general[c], &fast[c], sizeof(float)), 0) << i << " " << c;
      }
    }
}

TEST(Aniso, ProbeCountAndLevelFollowTheRatio) {
  FilterOptions opt;
  AnisoFilter f(texture64(), opt);
  LookupStats st;
  f.lookup({{0.5, 0.5}, {8.0 / 64, 0.0}, {0.0, 2.0 / 64}}, &st);  // ratio 4: N = 4, lod = log2(8 / 4)
  EXPECT_NEAR(st.lod, 1.0, 1e-12);
  EXPECT_EQ(st.texels, 4 * 4);  // lod exactly 1: one level, 4 texels per probe
  LookupStats st2;
  f.lookup({{0.5, 0.5}, {7.0 / 64, 0.0}, {0.0, 2.0 / 64}}, &st2);  // ratio 3.5: N = ceil = 4
  EXPECT_NEAR(st2.lod, std::log2(7.0 / 4), 1e-12);
  EXPECT_EQ(st2.texels, 4 * 8);  // between levels 0 and 1
}

TEST(Aniso, RatioBeyondTheClampUsesMaxAnisoProbes) {
  FilterOptions opt;
  opt.max_aniso = 8;
  AnisoFilter f(texture64(), opt);
  LookupStats st;
  f.lookup({{0.5, 0.5}, {32.0 / 64, 0.0}, {0.0, 0.5 / 64}}, &st);  // ratio 64 > 8
  EXPECT_NEAR(st.lod, 2.0, 1e-12);                                 // log2(32 / 8)
  EXPECT_EQ(st.texels, 8 * 4);
  LookupStats zero_minor;
  f.lookup({{0.5, 0.5}, {32.0 / 64, 0.0}, {0.0, 0.0}}, &zero_minor);  // one axis zero: ratio inf
  EXPECT_NEAR(zero_minor.lod, 2.0, 1e-12);
}

// A texture that varies only along v, and a footprint whose major axis lies along u: every probe reads
// the same row values, so the result equals one trilinear probe at the same level.
TEST(Aniso, ProbesAlongAConstantDirectionMatchOneProbe) {
  Image img(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = Texel(float((y * 37) % 64) / 64.0f);
  TexturePtr tex = make_texture(std::move(img));
  FilterOptions opt;
  AnisoFilter aniso(tex, opt);
  TrilinearFilter tri(tex, opt);
  Footprint fp{{0.3, 0.61}, {12.0 / 64, 0.0}, {0.0, 1.5 / 64}};
  LookupStats st;
  Texel a = aniso.lookup(fp, &st);
  Texel t = tri.at_lod(fp.uv, st.lod, nullptr);
  EXPECT_NEAR(a.r, t.r, 1e-6);  // the same float operations averaged in double: rounding only
}

}  // namespace
}  // namespace tt
