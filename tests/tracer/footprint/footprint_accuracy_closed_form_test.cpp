// Footprint accuracy on the closed-form cases (planes facing and tilted, a sphere, the inside of a
// cylinder, a plane in a flat mirror, a plane under a glass slab): every method against the exact J.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/tracer/footprint/footprint_cases.h"
#include "tracer/geometry/embree_scene.h"

namespace tt {
namespace {

using test::kAniso;
using test::kCone;
using test::kDiff;

std::vector<test::FootprintCase> closed_form_cases() {
  std::vector<test::FootprintCase> out;
  for (double a : test::kTiltAngles) out.push_back(test::tilted_plane_case(a));
  out.push_back(test::sphere_case());
  out.push_back(test::cylinder_inside_case());
  out.push_back(test::flat_mirror_case());
  out.push_back(test::glass_slab_case());
  return out;
}

// The differentials are the chain rule of the same geometry the closed forms solve, evaluated in double
// on hits refined in double: they differ by rounding alone, ~1e-16 per operation over a few hundred
// operations, amplified by 1 / cos(theta) (<= ~1e3 on the sphere's and the 85 degree plane's grazing
// pixels): <= ~1e-11. The bound asked of them is 1e-4 relative; the assertion is the tighter 1e-9 on every
// pixel (the largest measured is ~1e-12), which any wrong term (a missing dt/dx, a transposed J) exceeds
// by many orders. The chosen level is then exact to ~1e-9 / ln 2 levels.
TEST(FootprintAccuracyClosedForm, DifferentialsAreExactOnEveryPixel) {
  for (const auto& c : closed_form_cases()) {
    const test::CaseResult r = test::measure_case(c);
    SCOPED_TRACE(c.name);
    EXPECT_GE(r.pixels, test::kCaseResolution * test::kCaseResolution / 4);
    EXPECT_EQ(r.rejected, 0);
    // The closed form and the traced ray describe the same point (uv of order 1..100: 1e-9 is rounding).
    EXPECT_LE(r.uv_mismatch, 1e-9);
    EXPECT_LE(r.method[kDiff].j_p99, 1e-4);
    EXPECT_LE(r.method[kDiff].j_max, 1e-9);
    EXPECT_LE(r.method[kDiff].level_max, 1e-8);
  }
}

// A plane at distance D facing a pinhole, pixel ray at angle alpha off the axis. The true footprint is
// the same at every pixel, D 2h / H world units per pixel step (the film maps affinely onto the plane).
// The isotropic cone has width t 2 tan(gamma / 2) = (D / cos alpha) 2h / H at the hit (tan(gamma / 2) =
// h / H, ray_cone.h) and is stretched by 1 / cos(theta) with theta = alpha here, so it is 1 / cos^2 alpha
// too wide: level error exactly -2 log2(cos alpha), 0 on the axis and 0.18 levels at this film's corner
// pixels (tan alpha = sqrt 2 15.5 / 16 tan 15 deg). Checked per pixel to 1e-9 (rounding), for both cone
// variants (the chosen level is the major axis, which they share).
TEST(FootprintAccuracyClosedForm, ConesOnAFacingPlaneAreOffByTheOffAxisFactorExactly) {
  const test::FootprintCase c = test::facing_plane_case();
  EmbreeScene geometry(c.scene);
  const int res = test::kCaseResolution;
  FootprintChainTracer tracer(c.scene, geometry, res, res);
  double largest = 0.0;
  for (int py = 0; py < res; ++py) {
    for (int px = 0; px < res; ++px) {
      const double x = px + 0.5, y = py + 0.5;
      const auto chain = tracer.walk(x, y);
      ASSERT_EQ(chain.size(), 1u);
      const auto truth = c.closed_form(x, y);
      ASSERT_TRUE(truth);
      const double cos_alpha = -chain[0].ray.ray.d.z;  // the camera looks down -z
      const double expected = -2.0 * std::log2(cos_alpha);
      const double level = test::chosen_level(truth->dx, truth->dy);
      for (size_t m : {kCone, kAniso}) {
        const Footprint& fp = chain[0].footprint[m];
        EXPECT_NEAR(test::chosen_level(fp.dx, fp.dy) - level, expected, 1e-9) << x << " " << y;
      }
      largest = std::max(largest, expected);
    }
  }
  const double corner = std::sqrt(2.0) * 15.5 / 16.0 * std::tan(15.0 * M_PI / 180.0);
  EXPECT_NEAR(largest, std::log2(1.0 + corner * corner), 1e-12);  // 1 / cos^2 = 1 + tan^2
}

// At the film's centre the pixel ray is the axis and meets the plane tilted by theta at incidence theta.
// The pixel's y step runs along the plane of incidence, t 2h / H / cos(theta) on the plane; its x step
// across it, t 2h / W: exactly the anisotropic cone's ellipse (w / cos theta along, w across, W = H). So
// cones-aniso gives the true major and minor levels, and the isotropic cone the true major level (the one
// a trilinear lookup reads) but a minor axis 1 / cos(theta) too long: an anisotropic filter reading it is
// log2(1 / cos theta) levels too blurry, 3.52 levels at 85 degrees. All to rounding (1e-9 levels).
TEST(FootprintAccuracyClosedForm, ConesAtTheCentreOfATiltedPlane) {
  for (double deg : test::kTiltAngles) {
    SCOPED_TRACE(deg);
    const test::FootprintCase c = test::tilted_plane_case(deg);
    EmbreeScene geometry(c.scene);
    FootprintChainTracer tracer(c.scene, geometry, test::kCaseResolution, test::kCaseResolution);
    const double centre = test::kCaseResolution / 2.0;
    const auto chain = tracer.walk(centre, centre);
    ASSERT_EQ(chain.size(), 1u);
    const auto truth = c.closed_form(centre, centre);
    ASSERT_TRUE(truth);
    const double major = test::chosen_level(truth->dx, truth->dy), minor = test::minor_level(truth->dx, truth->dy);
    const Footprint &iso = chain[0].footprint[kCone], &aniso = chain[0].footprint[kAniso];
    EXPECT_NEAR(test::chosen_level(aniso.dx, aniso.dy), major, 1e-9);
    EXPECT_NEAR(test::minor_level(aniso.dx, aniso.dy), minor, 1e-9);
    EXPECT_NEAR(test::chosen_level(iso.dx, iso.dy), major, 1e-9);
    EXPECT_NEAR(test::minor_level(iso.dx, iso.dy) - minor, -std::log2(std::cos(deg * M_PI / 180.0)), 1e-9);
  }
}

// Over the whole image the same holds with the off-axis factor of the facing plane added. Measured on this
// 32 x 32 film (docs/footprints.md): the chosen (major-axis) level of either cone stays within 0.18
// levels at the 99th percentile at every tilt (the off-axis bound of the facing plane, which the tilt does
// not make worse), while the isotropic cone's minor-axis error grows with the tilt to a median of 2.4
// levels at 85 degrees (the rows nearer the camera see the plane less obliquely than the centre, so the
// median is below the centre's 3.52). The assertions bound those measurements with a margin of about
// 0.02 levels, and check the growth is monotonic.
TEST(FootprintAccuracyClosedForm, IsotropicConesLoseTheAnisotropyOfTiltedPlanes) {
  double previous = -1.0;
  for (double deg : test::kTiltAngles) {
    SCOPED_TRACE(deg);
    const test::CaseResult r = test::measure_case(test::tilted_plane_case(deg));
    for (size_t m : {kCone, kAniso}) EXPECT_LE(r.method[m].level_p99, 0.19);
    EXPECT_LE(r.method[kAniso].minor_p99, 0.25);
    EXPECT_GT(r.method[kCone].minor_median, previous);
    previous = r.method[kCone].minor_median;
    // Both variants share the chosen level on a plane (their major axis is the same vector).
    for (size_t i = 0; i < r.level_error[kCone].size(); ++i)
      ASSERT_NEAR(r.level_error[kCone][i], r.level_error[kAniso][i], 1e-9);
  }
  EXPECT_GE(previous, 2.3);  // 85 degrees: measured 2.41
}

}  // namespace
}  // namespace tt
