// The film's pixel filters (tracer/scene/pixel_filter.h): the Gaussian's warp is the inverse of its truncated
// distribution, and the samples it places have the filter's moments; the renderer uses it for every sample.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/tracer/scene_builders.h"
#include "texture/filters/filter.h"
#include "tracer/scene/pixel_filter.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_description.h"

namespace tt {
namespace {

constexpr double kS2 = kGaussianPixelSigma * 1.4142135623730951;

// The truncated Gaussian's distribution on [-R, R], in closed form through erf.
double truncated_cdf(double t) { return 0.5 * (1.0 + std::erf(t / kS2) / std::erf(kGaussianPixelRadius / kS2)); }

TEST(PixelFilter, GaussianWarpInvertsTheTruncatedDistribution) {
  // F(F^-1(u)) = u: erf is evaluated to ~1 ulp and the two Newton steps leave erf^-1 at double rounding, so
  // the round trip is exact to a few 1e-16; 1e-13 leaves room without hiding a wrong formula (the single-
  // precision start alone is off by ~1e-7).
  for (int i = 1; i < 1000; ++i) {
    const double u = i / 1000.0;
    EXPECT_NEAR(truncated_cdf(gaussian_pixel_offset(u)), u, 1e-13) << "u = " << u;
  }
}

TEST(PixelFilter, GaussianWarpIsCentredSymmetricMonotoneAndBounded) {
  EXPECT_EQ(gaussian_pixel_offset(0.5), 0.0);  // the centre stratum's centre lands on the pixel centre
  double prev = -kGaussianPixelRadius;
  for (int i = 0; i <= 4096; ++i) {
    const double u = i / 4096.0, t = gaussian_pixel_offset(u);
    EXPECT_NEAR(gaussian_pixel_offset(1.0 - u), -t, 1e-13);  // erf is odd; only rounding differs
    EXPECT_GE(t, prev);
    EXPECT_LE(std::abs(t), kGaussianPixelRadius);
    prev = t;
  }
  EXPECT_NEAR(gaussian_pixel_offset(0.0), -kGaussianPixelRadius, 1e-9);
  EXPECT_NEAR(gaussian_pixel_offset(1.0), kGaussianPixelRadius, 1e-9);
}

TEST(PixelFilter, GaussianSamplesHaveTheTruncatedGaussiansVariance) {
  // Var = sigma^2 (1 - 2 a phi(a) / (2 Phi(a) - 1)), a = R / sigma = 3, for a normal truncated to [-a, a]
  // sigma. The midpoint rule over u is the expectation's quadrature, with error O(1/N^2) times the
  // integrand's second derivative (bounded: the offset's slope is 1/pdf <= 1/pdf(3 sigma)); at N = 20000
  // that is below 1e-7, far under the 1.1 % the truncation itself removes from sigma^2.
  const int n = 20000;
  double sum2 = 0.0, sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = gaussian_pixel_offset((i + 0.5) / n);
    sum += t;
    sum2 += t * t;
  }
  const double a = kGaussianPixelRadius / kGaussianPixelSigma, phi = std::exp(-0.5 * a * a) / std::sqrt(2.0 * M_PI);
  const double var = kGaussianPixelSigma * kGaussianPixelSigma * (1.0 - 2.0 * a * phi / std::erf(a / std::sqrt(2.0)));
  EXPECT_NEAR(sum / n, 0.0, 1e-12);
  EXPECT_NEAR(sum2 / n, var, 1e-6);
  EXPECT_LT(var, 0.25 * 0.99);  // the truncation is visible: the test could tell 3-sigma from no cut
}

TEST(PixelFilter, EwaMatchesTheGaussianPixelsSigmaAndCut) {
  // ewa's Gaussian exp(-alpha r^2) on the ellipse of R pixel steps has screen-space variance R^2 / (2 alpha)
  // before its cut at R: the Gaussian pixel's sigma^2 = 1/4 and cut 1.5 give R = 1.5, alpha = 4.5 (exact in
  // double); the box keeps the published kernel.
  const EwaKernel g = ewa_kernel_for(PixelFilter::Gaussian);
  EXPECT_EQ(g.radius, kGaussianPixelRadius);
  EXPECT_EQ(g.alpha, 4.5);
  EXPECT_EQ(g.radius * g.radius / (2.0 * g.alpha), kGaussianPixelSigma * kGaussianPixelSigma);
  const EwaKernel b = ewa_kernel_for(PixelFilter::Box);
  EXPECT_EQ(b.alpha, FilterOptions{}.ewa_alpha);
  EXPECT_EQ(b.radius, FilterOptions{}.ewa_radius);
}

TEST(PixelFilter, BoxLeavesPositionsAloneAndGaussianReachesTheNeighbours) {
  const glm::dvec2 u(0.3, 0.8);
  EXPECT_EQ(warp_to_pixel_filter(PixelFilter::Box, u), u);
  const glm::dvec2 g = warp_to_pixel_filter(PixelFilter::Gaussian, glm::dvec2(0.001, 0.999));
  EXPECT_LT(g.x, 0.0);  // outside the pixel's own square: the filter overlaps the neighbours
  EXPECT_GT(g.y, 1.0);
  EXPECT_EQ(parse_pixel_filter("gaussian"), PixelFilter::Gaussian);
  EXPECT_EQ(parse_pixel_filter("box"), PixelFilter::Box);
  EXPECT_FALSE(parse_pixel_filter("tent"));
}

// A checker floor seen to the horizon: every pixel's value depends on where its samples land.
SceneDescription checker_floor() {
  SceneDescription s;
  s.file = "checker floor (test)";
  s.camera = test::pinhole({0.0, 1.0, 0.0}, {0.0, 0.7, -10.0}, 50.0);
  TextureDesc checks;
  checks.kind = TextureDesc::Kind::Checker;
  checks.name = "checks";
  s.textures.push_back(checks);
  const int floor = test::add_material(s, MaterialDesc::Kind::Diffuse);
  s.materials[floor].texture = 0;
  test::add_quad(s, floor, glm::dmat4(1.0), {200, 200}, {100, 100});
  LightDesc sky;
  sky.kind = LightDesc::Kind::Ambient;
  sky.intensity = glm::dvec3(1.0);
  s.lights = {sky};
  return s;
}

OutputImage render(const SceneDescription& s, PixelFilter filter, PixelSamples samples, int spp, int threads) {
  RenderOptions o = test::film_options(s, 24, spp, samples, filter);
  o.threads = threads;
  return Renderer(s, o).run();
}

TEST(PixelFilter, TheRendererPlacesSamplesWithTheFilter) {
  // One centred sample per pixel lands on the pixel centre under either filter: the images are equal.
  // Jittered samples move under the Gaussian: the images differ, and the render is still the same bits on
  // 1 and 2 threads (a pixel's samples depend on its coordinates alone).
  const SceneDescription s = checker_floor();
  EXPECT_EQ(render(s, PixelFilter::Box, PixelSamples::Centred, 1, 1).data,
            render(s, PixelFilter::Gaussian, PixelSamples::Centred, 1, 1).data);
  const OutputImage one = render(s, PixelFilter::Gaussian, PixelSamples::Jittered, 4, 1);
  EXPECT_EQ(one.data, render(s, PixelFilter::Gaussian, PixelSamples::Jittered, 4, 2).data);
  EXPECT_NE(one.data, render(s, PixelFilter::Box, PixelSamples::Jittered, 4, 1).data);
}

}  // namespace
}  // namespace tt
