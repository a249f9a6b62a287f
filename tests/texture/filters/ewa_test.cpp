// EWA: the level of the clamped minor axis, the reconstruction term at magnification, and the caps.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/ewa_filter.h"

namespace tt {
namespace {

TEST(Ewa, LevelIsTheClampedMinorAxis) {
  TexturePtr tex = make_texture(test::random_image(64, 64, 4));
  EwaFilter f(tex, FilterOptions{});
  LookupStats a;
  f.lookup({{0.5, 0.5}, {16.0 / 64, 0.0}, {0.0, 2.0 / 64}}, &a);  // ratio 8 <= 16: minor 2 texels
  EXPECT_NEAR(a.lod, 1.0, 1e-12);                                 // closed-form axes in double
  LookupStats b;
  f.lookup({{0.5, 0.5}, {64.0 / 64, 0.0}, {0.0, 1.0 / 64}}, &b);  // ratio 64: minor raised to 64 / 16
  EXPECT_NEAR(b.lod, 2.0, 1e-12);
}

// J = 0 on a single bright texel: the response must be a smooth bump, no holes (every lookup reads a
// texel) and no pops (a texel entering the ellipse adds weight from 0). Sweeping uv in steps of 1/1000
// texel, the Gaussian's steepest slope (~2 alpha r e^(-alpha r^2) normalised by a weight sum >= ~0.9,
// well under 3 per texel) bounds each step's change by ~0.003; a cut without the lowering jumps by ~0.05.
TEST(Ewa, MagnificationIsContinuousAndHasNoHoles) {
  Image img(8, 8, Texel(0.0f));
  img.at(4, 4) = Texel(1.0f);
  EwaFilter f(make_texture(std::move(img)), FilterOptions{});
  double prev = -1.0, peak = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    const double x = 2.5 + k / 1000.0;  // texel-index units across texels 3, 4, 5
    LookupStats st;
    const double v = f.lookup({{(x + 0.5) / 8, 4.5 / 8}, {0.0, 0.0}, {1e-30, 0.0}}, &st).r;
    ASSERT_GE(st.texels, 1) << x;
    ASSERT_LE(st.texels, 5) << x;  // the unit disc holds at most 5 lattice points
    if (prev >= 0.0) {
      ASSERT_LT(std::abs(v - prev), 0.004) << "pop at x = " << x;
    }
    prev = v;
    peak = std::max(peak, v);
  }
  EXPECT_GT(peak, 0.5);  // at the texel's centre its own weight dominates (neighbours sit at r = 1: 0)
}

// A footprint far larger than the texture reads at most 2 * ewa_max_texels texels.
// The kernel's second moment on a texture whose red channel is (x - 32)^2, read at texel 32's centre with
// a footprint of one texel a pixel step (level 0 alone): the lookup returns sum w dx^2 / sum w, the
// kernel's variance along x on the texel grid. Expected: the definition of the weights, w = exp(-alpha
// r^2) - exp(-alpha) with r^2 = d^T E^-1 d and E = (R^2 + alpha / 2) I, summed here over the lattice
// independently of the filter's kernels. The kernels' weight error (2.2e-7 + alpha 1.2e-7 + 2e-7 <= 1.2e-6
// of a weight at alpha = 6, tests/texture/filters/ewa_block_test.cpp) and float sums of ~30 terms stay below 1e-5
// relative; 1e-4 leaves room. The
// same moments tell the kernels apart: 0.259 texel^2 for the classic (2, 1), 0.431 for the Gaussian
// pixel's match (4.5, 1.5).
double lattice_variance(double alpha, double radius) {
  const double e = radius * radius + 0.5 * alpha;
  double s = 0.0, sw = 0.0;
  for (int i = -6; i <= 6; ++i) {
    for (int j = -6; j <= 6; ++j) {
      const double r2 = (i * i + j * j) / e;
      if (r2 > 1.0) continue;
      const double w = std::exp(-alpha * r2) - std::exp(-alpha);
      s += w * i * i;
      sw += w;
    }
  }
  return s / sw;
}

TEST(Ewa, RadiusAndAlphaSetTheKernelsMoments) {
  Image img(64, 64, Texel(0.0f));
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = Texel(float((x - 32) * (x - 32)), 0.0f, 0.0f, 1.0f);
  TexturePtr tex = make_texture(std::move(img));
  for (auto [alpha, radius] : {std::pair{2.0, 1.0}, {4.5, 1.5}, {6.0, 1.0}, {3.0, 2.0}}) {
    FilterOptions o;
    o.ewa_alpha = alpha;
    o.ewa_radius = radius;
    EwaFilter f(tex, o);
    LookupStats st;
    const double v = f.lookup({{32.5 / 64, 32.5 / 64}, {1.0 / 64, 0.0}, {0.0, 1.0 / 64}}, &st).r;
    ASSERT_NEAR(st.lod, 0.0, 1e-12);
    const double expected = lattice_variance(alpha, radius);
    EXPECT_NEAR(v, expected, 1e-4 * expected) << "alpha " << alpha << " radius " << radius;
  }
  EXPECT_NEAR(lattice_variance(2.0, 1.0), 0.259, 1e-3);
  EXPECT_NEAR(lattice_variance(4.5, 1.5), 0.431, 1e-3);
}

TEST(Ewa, TexelsReadPerLookupAreCapped) {
  TexturePtr tex = make_texture(test::random_image(256, 256, 8));
  FilterOptions opt;
  opt.ewa_max_texels = 500;
  EwaFilter f(tex, opt);
  for (double s : {0.01, 0.1, 1.0, 10.0, 1e6}) {
    LookupStats st;
    f.lookup({{0.3, 0.4}, {s, s}, {-s / 3, s / 2}}, &st);
    EXPECT_LE(st.texels, 2 * 500) << s;
  }
}

// A footprint whose ellipse spans ~1e22 texels (kept by the lookup fuzzer: the texel cap must be tested
// before any texel index is formed, or the bounds overflow int64) reads the coarsest level, a single texel
// holding the texture's mean (box downsampling of 8 x 8: the mean of 64 floats, within 1e-6).
TEST(Ewa, FootprintFarBeyondTheCapReadsTheCoarsestLevel) {
  const Image img = test::random_image(8, 8, 5);
  double mean = 0.0;
  for (const Texel& t : img.texels) mean += t.r / 64.0;
  EwaFilter f(make_texture(Image(img)), FilterOptions{});
  LookupStats st;
  const Texel c = f.lookup({{0.5, 8.5}, {0.01, 0.0}, {0.0, 8.9e21}}, &st);
  EXPECT_NEAR(c.r, mean, 1e-6);
  EXPECT_EQ(st.texels, 4);  // the coarsest level's bilinear read
}

TEST(Ewa, ConstantTextureGivesTheConstant) {
  EwaFilter f(make_texture(Image(16, 16, Texel(0.25f))), FilterOptions{});
  for (double s : {0.0, 0.01, 0.3, 3.0})
    EXPECT_NEAR(f.lookup({{0.1, 0.9}, {s, 0.5 * s}, {0.0, 0.1 * s}}, nullptr).g, 0.25, 1e-6);  // float sum
}

}  // namespace
}  // namespace tt
