// The benchmark's headline as a regression test: on the checker plane (scenes/checker-plane.json), with
// the film's Gaussian pixel filter, `ewa` at one sample per pixel centre has less error against the
// high-sample reference than point sampling at 64 samples per pixel (docs/filters.md, docs/benchmarks.md).
// The gap grows with resolution (docs/filters.md, "A Gaussian pixel to match"). Here, 128^2 against a
// 256-spp reference (whose own noise, about point sampling at 256 spp, lowers both figures): ewa 37.32,
// point 64 35.54, the classic kernel (alpha 2, radius 1) 32.46 dB. The classic kernel must not pass: it
// under-filters against the Gaussian pixel, and the test must tell the two kernels apart.
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "tests/tracer/scene_builders.h"
#include "tracer/output/image_metrics.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

OutputImage render(const SceneDescription& s, const std::string& filter, int spp, PixelSamples samples,
                   double ewa_alpha = 0.0, double ewa_radius = 0.0, bool reference = false) {
  RenderOptions o = test::film_options(s, 128, spp, samples, PixelFilter::Gaussian);
  o.filter = filter;
  if (ewa_alpha > 0.0) {  // else the kernel matching the Gaussian pixel filter
    o.ewa_from_pixel_filter = false;
    o.filtering.ewa_alpha = ewa_alpha;
    o.filtering.ewa_radius = ewa_radius;
  }
  o.reference = reference;
  return Renderer(s, o).run();
}

double psnr(const OutputImage& test, const OutputImage& ref) {
  return psnr_from_mse(mse_rgb(test, ref)).value_or(99.0);
}

TEST(Headline, EwaAtOneCentredSampleBeatsPointSamplingAt64WithTheGaussianPixel) {
  const SceneDescription s = load_scene_file(test::source_dir() + "/scenes/checker-plane.json");
  const OutputImage ref = render(s, "point", 256, PixelSamples::Jittered, 0.0, 0.0, true);
  const double ewa = psnr(render(s, "ewa", 1, PixelSamples::Centred), ref);
  const double point64 = psnr(render(s, "point", 64, PixelSamples::Jittered), ref);
  const double classic = psnr(render(s, "ewa", 1, PixelSamples::Centred, 2.0, 1.0), ref);
  // The renders are deterministic, so the margin guards against regressions, not noise: 1 dB of the 1.78
  // measured; the classic kernel is 4.9 dB below the matched one.
  EXPECT_GT(ewa, point64 + 1.0) << "ewa " << ewa << " dB, point 64 spp " << point64 << " dB, classic ewa " << classic;
  EXPECT_LT(classic, point64) << "the classic kernel " << classic << " dB against point 64 " << point64;
}

}  // namespace
}  // namespace tt
