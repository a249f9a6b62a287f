// Level choice under rotation and anisotropy, and the over-blur of the axis-aligned filters at 45 degrees.
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/filter_registry.h"

namespace tt {
namespace {

constexpr int kSize = 256;
constexpr double kMinor = 2.0;  // texels

// J = R(theta) diag(ratio * minor, minor), in uv units of a kSize^2 texture.
Footprint rotated(double ratio, double theta, glm::dvec2 uv = {0.5, 0.5}) {
  const double c = std::cos(theta), s = std::sin(theta), a = ratio * kMinor / kSize, b = kMinor / kSize;
  return {uv, {a * c, a * s}, {-b * s, b * c}};
}

TEST(Rotation, EwaAndAnisoKeepTheMinorAxisLevelTrilinearDoesNot) {
  TexturePtr tex = make_texture(test::random_image(kSize, kSize, 1));
  FilterOptions opt;  // max_aniso 16
  auto ewa = make_filter("ewa", tex, opt), aniso = make_filter("aniso", tex, opt);
  auto tri = make_filter("trilinear", tex, opt);
  const double minor_lod = std::log2(kMinor);
  for (double ratio : {1.0, 1.5, 2.0, 3.0, 4.0, 8.0, 16.0, 24.0, 32.0})
    for (int k = 0; k < 48; ++k) {
      const double theta = 2 * std::numbers::pi * k / 48;
      const Footprint fp = rotated(ratio, theta);
      LookupStats se, sa, st;
      ewa->lookup(fp, &se);
      aniso->lookup(fp, &sa);
      tri->lookup(fp, &st);
      // Within the clamp the minor axis decides; beyond it the minor axis is raised to major / 16.
      // Tolerances: the closed-form singular values in double, ~1e-15 relative.
      const double ewa_want = std::log2(std::max(kMinor, ratio * kMinor / 16));
      EXPECT_NEAR(se.lod, ewa_want, 1e-9) << "ewa ratio " << ratio << " theta " << theta;
      // Aniso: N = ceil(ratio) probes, each at the level of major / N, which lies in (minor / 2, minor].
      const double n = std::min(std::ceil(ratio), 16.0);
      EXPECT_NEAR(sa.lod, std::log2(ratio * kMinor / n), 1e-9) << "aniso ratio " << ratio << " theta " << theta;
      if (ratio <= 16) {
        EXPECT_LE(sa.lod, minor_lod + 1e-9);
        EXPECT_GT(sa.lod, minor_lod - 1.0);
      }
      // Trilinear takes the major axis: log2(ratio) levels too blurry.
      EXPECT_NEAR(st.lod - minor_lod, std::log2(ratio), 1e-9) << "trilinear ratio " << ratio;
    }
}

// Blur, measured on white noise: a filter with weights w_k turns texel variance s^2 into s^2 sum w_k^2,
// so var(texels) / var(output) = 1 / sum w_k^2 is the effective number of texels averaged. For a 45
// degree footprint of 16 x 1 texels the axis-aligned filters (ripmap, sat) average over the bounding box,
// ~(17 / sqrt 2)^2 = 144 texels, while ewa follows the ellipse. 4000 random lookups estimate each
// variance to ~2 % (sqrt(2 / 4000)), so the thresholds below (well under the measured factors) cannot pass by noise.
double effective_texels(const TextureFilter& f, double var_texel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double c = std::cos(std::numbers::pi / 4), s = c;
    const Footprint fp{{u(rng), u(rng)}, {16.0 * c / kSize, 16.0 * s / kSize}, {-1.0 * s / kSize, 1.0 * c / kSize}};
    const double v = f.lookup(fp, nullptr).r;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  return var_texel / var;
}

TEST(Rotation, AxisAlignedFiltersOverBlurAFortyFiveDegreeFootprint) {
  TexturePtr tex = make_texture(test::random_image(kSize, kSize, 2));
  const double var_texel = 1.0 / 12.0;  // uniform [0, 1)
  FilterOptions opt;
  opt.reference_samples = 256;
  const double ewa = effective_texels(*make_filter("ewa", tex, opt), var_texel);
  const double ref = effective_texels(*make_filter("reference", tex, opt), var_texel);
  const double rip = effective_texels(*make_filter("ripmap", tex, opt), var_texel);
  const double sat = effective_texels(*make_filter("sat", tex, opt), var_texel);
  std::cout << "effective texels averaged, 45 deg 16x1 footprint: reference " << ref << ", ewa " << ewa << ", ripmap "
            << rip << " (" << rip / ewa << "x ewa), sat " << sat << " (" << sat / ewa << "x ewa)\n";
  EXPECT_GT(rip, 3.0 * ewa);  // measured 8.7x: the box plus bilinear reads of coarse images
  EXPECT_GT(sat, 2.5 * ewa);  // measured 3.2x: the box over (17 / sqrt 2)^2 texels
  // ... and ewa stays within a factor of 3 of the reference's own blur (Gaussian vs box weights).
  EXPECT_LT(ewa, 3.0 * ref);
  EXPECT_GT(ewa, ref / 3.0);
}

}  // namespace
}  // namespace tt
