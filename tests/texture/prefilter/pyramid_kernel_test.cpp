// Pyramid low-pass filters: exact constants, kept means, and the frequency response each promises.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/prefilter/pyramid.h"

namespace tt {
namespace {

const PyramidKernel kAll[] = {PyramidKernel::Box, PyramidKernel::Tent, PyramidKernel::Lanczos3, PyramidKernel::Kaiser};

TEST(PyramidKernel, NamesRoundTrip) {
  for (PyramidKernel f : kAll) EXPECT_EQ(parse_pyramid_kernel(to_string(f)), f);
  EXPECT_FALSE(parse_pyramid_kernel("gauss").has_value());
}

TEST(PyramidKernel, TentHalvingIsOneThreeThreeOne) {
  // The tent of one coarse texel integrated over fine texels of half that width: 1/8, 3/8, 3/8, 1/8.
  auto taps = resample_taps(PyramidKernel::Tent, 8, 4, Wrap::Repeat);
  ASSERT_EQ(taps[1].size(), 4u);
  const double expect[] = {0.125, 0.375, 0.375, 0.125};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(taps[1][size_t(k)].index, 1 + k);
    EXPECT_NEAR(taps[1][size_t(k)].weight, expect[k], 1e-15);
  }
  // At the edge the taps wrap: repeat reaches the last texel, clamp the first, black nothing.
  EXPECT_EQ(resample_taps(PyramidKernel::Tent, 8, 4, Wrap::Repeat)[0][0].index, 7);
  EXPECT_EQ(resample_taps(PyramidKernel::Tent, 8, 4, Wrap::Clamp)[0][0].index, 0);
  EXPECT_EQ(resample_taps(PyramidKernel::Tent, 8, 4, Wrap::Black)[0][0].index, -1);
}

TEST(PyramidKernel, EveryFilterKeepsAConstantExactly) {
  for (PyramidKernel f : kAll)
    for (Wrap w : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror})
      for (auto [wd, ht] : {std::pair{64, 64}, {1000, 37}, {3, 5}, {7, 1}}) {
        Image base(wd, ht, Texel(0.3f, 0.6f, 0.9f, 1.0f));
        MipPyramid mip(base, f, {w, w});
        for (int l = 1; l < mip.levels(); ++l)
          for (const Texel& t : mip.level(l).texels)  // weights sum to 1 up to double rounding
            for (int c = 0; c < 4; ++c)
              ASSERT_NEAR(t[c], base.texels[0][c], 2e-6f)
                  << to_string(f) << " " << to_string(w) << " " << wd << "x" << ht << " level " << l;
      }
}

TEST(PyramidKernel, BlackWrapDarkensTheEdgeOnly) {
  Image base(16, 16, Texel(1.0f));
  MipPyramid mip(base, PyramidKernel::Tent, {Wrap::Black, Wrap::Black});
  const Image& l1 = mip.level(1);
  EXPECT_NEAR(l1.at(0, 4).r, 7.0f / 8.0f, 1e-6f);  // the 1/8 tap outside reads black
  EXPECT_NEAR(l1.at(4, 4).r, 1.0f, 1e-6f);
}

// Box and tent weights form an exact partition of unity: every level keeps the mean (repeat wrap).
// Lanczos3 and Kaiser are renormalised per coarse texel, which moves the mean where the fine texels'
// weight totals differ from m/n: measured at most 3.1e-4 (lanczos3) and 1.5e-4 (kaiser) relative on these
// noise textures; 1e-3 is asserted.
TEST(PyramidKernel, MeansAreKept) {
  for (PyramidKernel f : kAll)
    for (auto [wd, ht] : {std::pair{256, 256}, {1000, 37}, {3, 5}, {129, 65}}) {
      Image base = test::random_image(wd, ht, unsigned(wd + ht));
      MipPyramid mip(base, f, {});
      const glm::dvec4 m0 = texel_mean(base);
      const double tol = (f == PyramidKernel::Box || f == PyramidKernel::Tent) ? 1e-5 : 1e-3;
      for (int l = 1; l < mip.levels(); ++l) {
        const glm::dvec4 ml = texel_mean(mip.level(l));
        for (int c = 0; c < 4; ++c)
          EXPECT_NEAR(ml[c], m0[c], tol * m0[c]) << to_string(f) << " " << wd << "x" << ht << " level " << l;
      }
    }
}

// Amplitude of the cosine of `cycles` per period in a row of level `img`, by a one-bin DFT over texel centres.
double amplitude(const Image& img, int cycles) {
  std::complex<double> sum = 0.0;
  double mean = 0.0;
  for (int x = 0; x < img.width; ++x) mean += img.at(x, 0).r;
  mean /= img.width;
  for (int x = 0; x < img.width; ++x) {
    double phase = 2.0 * std::numbers::pi * cycles * (x + 0.5) / img.width;
    sum += (img.at(x, 0).r - mean) * std::polar(1.0, -phase);
  }
  return 2.0 * std::abs(sum) / img.width;
}

// Level 1 of a 256-wide cosine of f cycles: amplitude gain of each filter. f = 32 is below the new
// Nyquist limit (64 cycles); f = 96 is above it and aliases to 128 - 96 = 32 cycles at level 1.
double gain(PyramidKernel filter, int f) {
  Image base(256, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 256; ++x)
      base.at(x, y) = Texel(float(0.5 + 0.5 * std::cos(2.0 * std::numbers::pi * f * (x + 0.5) / 256.0)));
  MipPyramid mip(base, filter, {});
  return amplitude(mip.level(1), f < 64 ? f : 128 - f) / 0.5;
}

TEST(PyramidKernel, FrequencyResponse) {
  const double w32 = 2.0 * std::numbers::pi * 32 / 256, w96 = 2.0 * std::numbers::pi * 96 / 256;
  // Closed forms for the halving filters: box [1 1]/2 has gain cos(w/2); tent [1 3 3 1]/8 has
  // (3 cos(w/2) + cos(3w/2)) / 4 (w in radians per fine texel).
  EXPECT_NEAR(gain(PyramidKernel::Box, 32), std::cos(w32 / 2), 1e-5);
  EXPECT_NEAR(gain(PyramidKernel::Box, 96), std::abs(std::cos(w96 / 2)), 1e-5);
  EXPECT_NEAR(gain(PyramidKernel::Tent, 32), (3 * std::cos(w32 / 2) + std::cos(1.5 * w32)) / 4, 1e-5);
  // Windowed sincs keep more of the pass band and let less of the stop band alias. Measured gains at
  // 32 / 96 cycles: box 0.924 / 0.383, tent 0.789 / 0.056, lanczos3 0.986 / 0.008, kaiser 0.974 / 0.0035.
  // The result is deterministic; the bounds leave margin for rounding only where they are tight.
  for (PyramidKernel f : {PyramidKernel::Lanczos3, PyramidKernel::Kaiser}) {
    double pass = gain(f, 32), stop = gain(f, 96);
    EXPECT_GT(pass, 0.96) << to_string(f);
    EXPECT_GT(pass, gain(PyramidKernel::Box, 32) + 0.04) << to_string(f);
    EXPECT_LT(stop, 0.02) << to_string(f);
    EXPECT_LT(stop, gain(PyramidKernel::Box, 96) / 20) << to_string(f);
  }
}

TEST(PyramidKernel, RingingIsClippedAtZero) {
  // A single bright texel on black: lanczos3's negative lobes would make neighbours negative.
  Image base(64, 64, Texel(0.0f, 0.0f, 0.0f, 1.0f));
  base.at(32, 32) = Texel(1.0f);
  MipPyramid mip(base, PyramidKernel::Lanczos3, {});
  for (int l = 1; l < mip.levels(); ++l)
    for (const Texel& t : mip.level(l).texels) {
      for (int c = 0; c < 3; ++c) ASSERT_GE(t[c], 0.0f);
      ASSERT_LE(t.a, 1.0f);
    }
}

TEST(PyramidKernel, BuildTimeIsRecorded) {
  Image base = test::random_image(128, 128);
  MipPyramid mip(base, PyramidKernel::Kaiser, {});
  EXPECT_GT(mip.build_ms(), 0.0);
  EXPECT_LT(mip.build_ms(), 60000.0);
}

}  // namespace
}  // namespace tt
