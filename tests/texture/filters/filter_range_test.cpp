// Every filter of the catalogue whose weights are non-negative returns, per channel, a value inside the
// texture's [min, max], and never NaN, for random footprints including the degenerate ones: J zero,
// 1e-30, 1e30, NaN, +-inf, one axis zero, and uv far outside or non-finite. One parameterised test over
// filter_catalog(), so a filter added to the catalogue is covered without touching this file.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "tests/support/special_values.h"
#include "texture/filters/filter_registry.h"

namespace tt {
namespace {

using test::kInf;
using test::kNaN;

// One J component: a magnitude from a list that spans every regime, with a random sign.
double component(std::mt19937& rng) {
  static const double mags[] = {0.0, 1e-30, 1e-6, 1e-3, 0.01, 0.05, 0.2, 1.0, 7.0, 1e30, kNaN, kInf};
  std::uniform_int_distribution<int> pick(0, int(std::size(mags)) - 1);
  std::bernoulli_distribution neg(0.5);
  const double m = mags[pick(rng)];
  return neg(rng) ? -m : m;
}

double coordinate(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 19);
  std::uniform_real_distribution<double> u(-3.0, 4.0);
  switch (kind(rng)) {
    case 0: return kNaN;
    case 1: return kInf;
    case 2: return -kInf;
    case 3: return 1e30;
    default: return u(rng);
  }
}

Footprint random_footprint(std::mt19937& rng) {
  Footprint fp;
  fp.uv = {coordinate(rng), coordinate(rng)};
  std::uniform_int_distribution<int> shape(0, 3);
  fp.dx = {component(rng), component(rng)};
  fp.dy = {component(rng), component(rng)};
  switch (shape(rng)) {
    case 0: fp.dy = glm::dvec2(0.0); break;  // one axis zero
    case 1: fp.dy = fp.dx * 1e-7; break;     // two nearly parallel axes (a needle)
    default: break;
  }
  return fp;
}

class FilterRange : public ::testing::TestWithParam<size_t> {};

TEST_P(FilterRange, StaysInsideTheTexelRangeForAnyFootprint) {
  const FilterEntry& entry = filter_catalog()[GetParam()];
  if (!entry.non_negative_weights) GTEST_SKIP() << entry.name << " has negative weights";
  // 13 x 7: odd on both axes, so non-power-of-two level sizes are exercised too.
  TexturePtr tex = make_texture(test::random_image(13, 7, 99));
  const TexelRange range = texel_range(tex->base());
  const Wrap wraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black};
  std::mt19937 rng(1234);
  for (Wrap wu : wraps)
    for (Wrap wv : wraps) {
      FilterOptions opt;
      opt.wrap = {wu, wv};
      opt.reference_samples = 64;  // the range property does not need accuracy; keeps the test fast
      auto filter = entry.make(tex, opt);
      // Black reads transparent black outside, so 0 joins the range when either axis is black.
      const bool black = wu == Wrap::Black || wv == Wrap::Black;
      const Texel lo = black ? glm::min(range.min, Texel(0.0f)) : range.min;
      const Texel hi = black ? glm::max(range.max, Texel(0.0f)) : range.max;
      for (int k = 0; k < 400; ++k) {
        const Footprint fp = random_footprint(rng);
        const Texel c = filter->lookup(fp, nullptr);
        auto where = [&](int ch) {
          std::ostringstream s;
          s << entry.name << " channel " << ch << " uv " << fp.uv.x << "," << fp.uv.y << " dx " << fp.dx.x << ","
            << fp.dx.y << " dy " << fp.dy.x << "," << fp.dy.y << " wrap " << to_string(wu) << "," << to_string(wv);
          return s.str();
        };
        for (int ch = 0; ch < 4; ++ch) {
          // A convex combination evaluated in float/double can overshoot by a few ulps of the largest
          // texel (texels are < 1): 1e-6 is ~16 float ulps at 1.
          ASSERT_TRUE(std::isfinite(c[ch])) << where(ch);
          ASSERT_GE(c[ch], lo[ch] - 1e-6f) << where(ch);
          ASSERT_LE(c[ch], hi[ch] + 1e-6f) << where(ch);
        }
      }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryFilter, FilterRange, ::testing::Range(size_t(0), filter_catalog().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           std::string n = filter_catalog()[info.param].name;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace tt
