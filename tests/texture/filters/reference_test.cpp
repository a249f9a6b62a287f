// The reference filter: exact on functions its bilinear reconstruction reproduces, convergent on the rest.
#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/reference_filter.h"

namespace tt {
namespace {

// A texture linear in x and y: bilinear reconstruction reproduces it exactly between texel centres, and
// the average of a linear function over a centrally symmetric parallelogram is its value at the centre.
TEST(Reference, AverageOfALinearRampIsItsValueAtTheCentre) {
  Image img(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) img.at(x, y) = Texel(0.01f * x, 0.02f * y, 0.01f * x + 0.005f * y, 1.0f);
  FilterOptions opt;
  opt.wrap = {Wrap::Clamp, Wrap::Clamp};
  ReferenceFilter f(make_texture(std::move(img)), opt);
  Footprint fp{{0.5, 0.45}, {0.2, 0.1}, {-0.05, 0.15}};  // stays inside the texel centres' hull
  LookupStats stats;
  Texel c = f.lookup(fp, &stats);
  const double x = 0.5 * 32 - 0.5, y = 0.45 * 32 - 0.5;  // centre in texel-index units
  // Float texels and a float lerp per sample: 1e-5 is ~100 ulps of the values (< 1).
  EXPECT_NEAR(c.r, 0.01 * x, 1e-5);
  EXPECT_NEAR(c.g, 0.02 * y, 1e-5);
  EXPECT_NEAR(c.b, 0.01 * x + 0.005 * y, 1e-5);
  EXPECT_EQ(stats.texels, 4LL * 32 * 32);  // default 1024 samples = 32 x 32 grid, 4 texels each
}

// The stratified grid converges to the exact box integral of the bilinear surface: with 256^2 samples
// the midpoint rule's error on a footprint of ~6 texels is well under 1e-3 of the texel contrast (1).
TEST(Reference, MoreSamplesConvergeToTheSameValue) {
  TexturePtr tex = make_texture(test::random_image(16, 16, 5));
  FilterOptions coarse, fine;
  coarse.reference_samples = 64 * 64;
  fine.reference_samples = 256 * 256;
  ReferenceFilter a(tex, coarse), b(tex, fine);
  Footprint fp{{0.3, 0.7}, {0.31, 0.07}, {0.02, 0.23}};
  Texel ca = a.lookup(fp, nullptr), cb = b.lookup(fp, nullptr);
  for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(ca[ch], cb[ch], 2e-3) << ch;
}

TEST(Reference, NonFiniteFootprintGivesTheMean) {
  TexturePtr tex = make_texture(test::random_image(8, 8, 3));
  ReferenceFilter f(tex, FilterOptions{});
  const glm::dvec4 m = texel_mean(tex->base());
  Texel c = f.lookup({{0.2, 0.2}, {std::nan(""), 0.0}, {0.0, 0.1}}, nullptr);
  for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(c[ch], m[ch], 1e-6);  // float rounding of a double mean
}

}  // namespace
}  // namespace tt
