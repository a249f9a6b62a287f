// `tracer footprint`: the per-bounce chain of one pixel, its JSON, and its errors.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/png_fixture.h"
#include "tests/support/test_paths.h"

namespace tt {
namespace {

std::string scene(const std::string& name) { return test::source_dir() + "/scenes/" + name; }

double frobenius(const nlohmann::json& j) {
  double s = 0.0;
  for (const char* c : {"dx", "dy"})
    for (int i = 0; i < 2; ++i) s += std::pow(j[c][i].get<double>(), 2);
  return std::sqrt(s);
}

double frobenius_difference(const nlohmann::json& a, const nlohmann::json& b) {
  double s = 0.0;
  for (const char* c : {"dx", "dy"})
    for (int i = 0; i < 2; ++i) s += std::pow(a[c][i].get<double>() - b[c][i].get<double>(), 2);
  return std::sqrt(s);
}

// The middle pixel of checker-plane.json looks at the ground 39 units away, 13.7 pixels below the horizon
// (the view is pitched down by atan(0.025), the half view is tan 25 deg over 256 pixels). On a plane uv is a
// ratio of linear functions of the film position, so the central difference's truncation is about
// h^2 / d^2 with d the distance to the horizon in pixels: (1e-4 / 13.7)^2 ~ 5e-11. Rounding: uv ~ 1250 on
// this 2500-period plane carries ~3e-13 of absolute error, which the difference divides by 2h = 2e-4:
// ~1.5e-9 against |J| ~ 0.68. The JSON holds doubles to 17 digits. The tolerance, 1e-6 relative, is 500x
// above both; a wrong transfer term or a swapped column is off by 1e-2 or more. The level (log2 of the
// longer axis) then agrees to 1e-6 / ln 2.
TEST(FootprintCli, FiniteDifferenceAndAnalyticJacobianAgreeOnTheCheckerPlane) {
  std::string out, err;
  ASSERT_EQ(test::run(test::tracer_command("footprint " + scene("checker-plane.json") + " --pixel 256 256 --json"),
                      &out, &err),
            0)
      << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["pixel"], nlohmann::json({256, 256}));
  EXPECT_EQ(j["resolution"], nlohmann::json({512, 512}));
  ASSERT_EQ(j["bounces"].size(), 1u);
  const auto& b = j["bounces"][0];
  EXPECT_EQ(b["kind"], "diffuse");
  EXPECT_EQ(b["leaves_by"], "end");
  EXPECT_EQ(b["texture"], "checks");
  EXPECT_EQ(b["texture_size"], nlohmann::json({256.0, 256.0}));
  ASSERT_FALSE(b["fd"].is_null());
  const double rel = frobenius_difference(b["J"], b["fd"]["J"]) / frobenius(b["fd"]["J"]);
  EXPECT_LE(rel, 1e-6);
  EXPECT_NEAR(b["fd"]["relative_difference"].get<double>(), rel, 1e-12);
  EXPECT_NEAR(b["level"].get<double>(), b["fd"]["level"].get<double>(), 1.5e-6);
  // The footprint is not trivial: grazing, so far longer along the view (dy) than across it.
  EXPECT_GT(b["aniso"].get<double>(), 10.0);
}

// The text form prints the same chain: one bounce with both Jacobians.
TEST(FootprintCli, TextOutputShowsTheAnalyticAndTheFiniteDifferenceJacobian) {
  std::string out, err;
  ASSERT_EQ(test::run(test::tracer_command("footprint " + scene("mirror-sphere.json") +
                                           " --pixel 100 120 --res 200x200 --footprint cones"),
                      &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("footprint cones"), std::string::npos) << out;
  EXPECT_NE(out.find("bounce 0"), std::string::npos) << out;
  EXPECT_NE(out.find("bounce 1"), std::string::npos) << out;
  EXPECT_NE(out.find("  fd  dx"), std::string::npos) << out;
}

TEST(FootprintCli, PixelOutsideTheFilmIsAnError) {
  for (const char* pixel : {"512 0", "0 512", "-1 5"}) {
    std::string out, err;
    EXPECT_NE(
        test::run(test::tracer_command("footprint " + scene("checker-plane.json") + " --pixel " + pixel), &out, &err),
        0)
        << pixel;
    EXPECT_NE(err.find("--pixel"), std::string::npos) << err;
    EXPECT_NE(err.find("outside the 512x512 film"), std::string::npos) << err;
    EXPECT_TRUE(out.empty()) << out;
  }
  std::string out, err;
  EXPECT_NE(test::run(test::tracer_command("footprint " + scene("checker-plane.json") + " --pixel 3 4 --res 4x4"), &out,
                      &err),
            0);
  EXPECT_NE(err.find("outside the 4x4 film"), std::string::npos) << err;
  EXPECT_NE(
      test::run(test::tracer_command("footprint " + scene("checker-plane.json") + " --pixel 1 1 --footprint cone"),
                &out, &err),
      0);
  EXPECT_NE(err.find("unknown method 'cone'"), std::string::npos) << err;
}

}  // namespace
}  // namespace tt
