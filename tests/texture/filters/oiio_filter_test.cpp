// The OIIO peer answers the same question as our filters on the same data.
#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/basic_filters.h"
#include "texture/filters/oiio_filter.h"

namespace tt {
namespace {

TEST(OiioFilter, MagnificationEqualsOurBilinear) {
  // With J = 0 both read level 0 bilinearly with the same texel-centre convention; the file holds
  // float32, so only the arithmetic order differs (float rounding, ~1e-7).
  auto tex = make_texture(test::random_image(64, 32, 21));
  BilinearFilter ours(tex, {});
  for (auto mode : {OiioFilter::Mode::Trilinear, OiioFilter::Mode::Aniso}) {
    OiioFilter peer(tex, {}, mode);
    for (glm::dvec2 uv : {glm::dvec2{0.3, 0.7}, {0.01, 0.99}, {0.5, 0.5}, {1.37, -0.2}}) {
      Footprint fp{uv, {0.0, 0.0}, {0.0, 0.0}};
      Texel a = ours.lookup(fp, nullptr), b = peer.lookup(fp, nullptr);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-5f) << peer.name() << " uv " << uv.x << "," << uv.y;
    }
  }
}

TEST(OiioFilter, HugeAndBrokenFootprintsGiveTheMean) {
  auto img = test::random_image(32, 32, 5);
  const glm::dvec4 mean = texel_mean(img);
  auto tex = make_texture(std::move(img));
  OiioFilter peer(tex, {}, OiioFilter::Mode::Trilinear);
  const double inf = std::numeric_limits<double>::infinity();
  for (double d : {10.0, inf, std::nan("")}) {
    Texel t = peer.lookup({{0.4, 0.6}, {d, 0.0}, {0.0, d}}, nullptr);
    // OIIO's 1x1 level is its own box average of a power-of-two image: the mean to float rounding.
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(t[c], mean[c], 1e-5) << "d = " << d;
  }
}

TEST(OiioFilter, ReportsThePyramidBytes) {
  auto tex = make_texture(test::random_image(64, 64, 1));
  OiioFilter peer(tex, {}, OiioFilter::Mode::Trilinear);
  // 64^2 + 32^2 + ... + 1 = 5461 texels of 16 bytes.
  EXPECT_EQ(peer.bytes(), 5461u * 16u);
}

}  // namespace
}  // namespace tt
