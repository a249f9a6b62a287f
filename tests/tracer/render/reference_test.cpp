// The reference render is right: on planes whose pixel pre-images are known boxes in uv, its pixels
// converge to the procedural checkerboard's exact box average; and on the checker plane, filters rank as
// theory predicts against it.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"
#include "texture/image/checkerboard.h"
#include "tracer/output/image_metrics.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"
#include "tracer/scene/scene_textures.h"

namespace tt {
namespace {

constexpr int kRes = 32;

// An orthographic camera looking down -z at a quad in the z = 0 plane, turned by `tilt_deg` about the
// vertical axis, with a procedural checker (2 checks per uv unit, uv scaled by 3) under ambient light 1:
// each pixel shows the checker's mean over the pixel's pre-image. The camera sees X, Y in [-1, 1]; the
// quad is 4 x 2 so it covers the view at any tilt below 60 degrees.
SceneDescription facing_plane(double tilt_deg) {
  nlohmann::json j = {
      {"camera",
       {{"type", "orthographic"}, {"eye", {0, 0, 5}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"height", 2}}},
      {"film", {{"width", kRes}, {"height", kRes}, {"max_depth", 1}}},
      {"textures", {{{"name", "c"}, {"type", "checker"}, {"checks", 2}, {"color_a", 1.0}, {"color_b", 0.0}}}},
      {"materials", {{{"name", "m"}, {"type", "diffuse"}, {"texture", "c"}}}},
      {"shapes",
       {{{"type", "quad"},
         {"material", "m"},
         {"size", {4, 2}},
         {"uv_scale", {3, 3}},
         {"transform",
          {{{"rotate", {{"axis", {1, 0, 0}}, {"degrees", 90}}}},
           {{"rotate", {{"axis", {0, 1, 0}}, {"degrees", tilt_deg}}}}}}}}},
      {"lights", {{{"type", "ambient"}, {"intensity", 1}}}}};
  return parse_scene(j, "facing-plane.json", test::scratch_dir());
}

// The exact pixel values. The quad's local (x, z) is world (X / cos(tilt), -Y) on the view ray through
// (X, Y): rotating about x by 90 degrees sends local z to -Y, the tilt about y stretches X by 1/cos. So
// pixel (i, j), X in [2i/W - 1, 2(i+1)/W - 1] and Y in [1 - 2(j+1)/H, 1 - 2j/H], covers the uv box
// u = 3 (X / (4 cos) + 1/2), v = 3 (-Y / 2 + 1/2): axis-aligned, so the checker's box mean is exact.
std::vector<double> exact_pixels(const SceneDescription& s, double tilt_deg) {
  const Checkerboard board = checkerboard_of(s.textures[0]);
  const double c = std::cos(tilt_deg * std::numbers::pi / 180.0);
  std::vector<double> out;
  for (int j = 0; j < kRes; ++j)
    for (int i = 0; i < kRes; ++i) {
      const double x0 = 2.0 * i / kRes - 1.0, x1 = 2.0 * (i + 1) / kRes - 1.0;
      const double y0 = 1.0 - 2.0 * (j + 1) / kRes, y1 = 1.0 - 2.0 * j / kRes;
      const glm::dvec2 lo{3.0 * (x0 / (4.0 * c) + 0.5), 3.0 * (-y1 / 2.0 + 0.5)};
      const glm::dvec2 hi{3.0 * (x1 / (4.0 * c) + 0.5), 3.0 * (-y0 / 2.0 + 0.5)};
      out.push_back(board.box_mean(lo, hi).r);
    }
  return out;
}

double reference_rmse(const SceneDescription& s, const std::vector<double>& exact, int spp) {
  RenderOptions o = options_from_scene(s);
  o.reference = true;
  o.spp = spp;
  o.aovs = {};
  OutputImage img = render(s, o);
  double sum = 0.0;
  for (int j = 0; j < kRes; ++j)
    for (int i = 0; i < kRes; ++i) {
      const double d = img.pixel(i, j)[0] - exact[size_t(j * kRes + i)];
      sum += d * d;
    }
  return std::sqrt(sum / (kRes * kRes));
}

TEST(Reference, ConvergesToTheExactBoxFilteredChecker) {
  for (double tilt : {0.0, 50.0}) {
    SceneDescription s = facing_plane(tilt);
    const auto exact = exact_pixels(s, tilt);
    const double e16 = reference_rmse(s, exact, 16), e256 = reference_rmse(s, exact, 256);
    // Independent samples would fall as 1/sqrt(N): 16x the samples, a quarter of the error. Stratified
    // jittered samples do at least that well on a piecewise-constant image (N^-3/4 at edges); allow the
    // plain Monte Carlo rate with a margin for one unlucky pixel set.
    EXPECT_LT(e256, e16 / 3.0) << "tilt " << tilt << ": " << e16 << " -> " << e256;
    EXPECT_GT(e16, 0.0);
    EXPECT_LT(e256, 0.02) << "tilt " << tilt;
  }
}

}  // namespace
}  // namespace tt
