// Footprint accuracy on paths through curved mirrors and glass, against central differences of real
// neighbouring rays traced through the same sequence of specular events.
#include <gtest/gtest.h>

#include "tests/tracer/footprint/footprint_cases.h"

namespace tt {
namespace {

using test::kAniso;
using test::kDiff;

std::vector<test::FootprintCase> fd_cases() {
  std::vector<test::FootprintCase> out{test::mirror_sphere_case()};
  for (int k = 1; k <= 3; ++k) out.push_back(test::mirror_tube_case(k));
  out.push_back(test::glass_sphere_case());
  return out;
}

// The finite differences themselves, on cases with a closed form: with the closed form removed the same
// case is measured against the finite difference instead. Differentials match the closed forms to ~1e-12
// (closed-form test), so what is measured here is the difference's own error, which kFdStep's estimate
// puts near 1e-9 and Richardson's check below kFdConverged = 1e-7 on every accepted pixel.
TEST(FootprintAccuracyFd, FiniteDifferencesReproduceTheClosedForms) {
  for (auto c :
       {test::tilted_plane_case(60.0), test::sphere_case(), test::glass_slab_case(), test::flat_mirror_case()}) {
    SCOPED_TRACE(c.name);
    c.closed_form = nullptr;
    const test::CaseResult r = test::measure_case(c);
    EXPECT_LE(r.rejected, r.pixels / 20);
    EXPECT_LE(r.method[kDiff].j_p99, 1e-7);
  }
}

// Truth error <= kFdConverged (1e-7) by Richardson's estimate on every accepted pixel, the differentials'
// own rounding far below it (~1e-11 as on the closed forms, times the few bounces): they must agree to
// 1e-6 at the 99th percentile, 10x above the truth's error bound. Measured: <= 7e-8. A wrong reflection or
// refraction term (the eta vs 1 / eta slip, a missing dn/dx) is off by 1e-2 or more. No more than 5% of
// the case's pixels may lack a converged truth (measured <= 4%: the stencils crossing the spheres'
// silhouettes and the glass sphere's total internal reflection boundary).
TEST(FootprintAccuracyFd, DifferentialsMatchRealNeighbourRaysThroughMirrorsAndGlass) {
  for (const auto& c : fd_cases()) {
    SCOPED_TRACE(c.name);
    const test::CaseResult r = test::measure_case(c);
    EXPECT_GE(r.pixels, test::kCaseResolution * test::kCaseResolution / 8);
    EXPECT_LE(r.rejected, r.pixels / 20);
    EXPECT_LE(r.method[kDiff].j_p99, 1e-6);
    EXPECT_LE(r.method[kDiff].level_max, 1e-5);
  }
}

// Ray cones carry one mean curvature. A cylinder bends the reflected rays across its axis only (curvature
// 1 / r there, 0 along), but the cone spreads by 2 H w with H = 1 / 2r in every direction: its ellipse has
// the wrong shape after the first bounce and the error compounds with every bounce. Measured minor-level
// median errors of cones-aniso: 1.37, 3.15, 3.72 levels after 1, 2, 3 bounces; asserted: above 1 level,
// growing from the first bounce to the third. (The major level happens to stay closer: 0.45, 0.33, 0.04.)
TEST(FootprintAccuracyFd, ConesCannotFollowACylindricalMirror) {
  double first = 0.0;
  for (int k = 1; k <= 3; ++k) {
    SCOPED_TRACE(k);
    const test::CaseResult r = test::measure_case(test::mirror_tube_case(k));
    EXPECT_GT(r.method[kAniso].minor_median, 1.0);
    if (k == 1) first = r.method[kAniso].minor_median;
    if (k == 3) {
      EXPECT_GT(r.method[kAniso].minor_median, first + 1.0);
    }
  }
}

}  // namespace
}  // namespace tt
