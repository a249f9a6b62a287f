// The cost of each footprint method (docs/footprints.md), per ray.
//
//   BM_FootprintAtHit/method:M   the footprint at a hit from what the ray carries: the transfer of the
//                                differentials to the tangent plane and the uv solve (differentials), or
//                                the cone's width there and its ellipse (cones, cones-aniso). Hits are
//                                precomputed: 4096 camera rays on a mirror sphere and a ground plane.
//   BM_BounceAtHit/method:M      carrying the footprint through a mirror bounce: the reflected
//                                differentials (which need the transfer), or the cone's reflection with the
//                                mean curvature.
//   BM_Render/method:M           a 1-spp render of scenes/mirror-sphere.json at 256 x 256 on one thread,
//                                no AOVs, with --footprint M.
// Methods: 0 differentials, 1 cones, 2 cones-aniso. Each reports s/ray (the time over the rays it served;
// printed with an SI prefix, e.g. 25n = 25 ns).
#include <benchmark/benchmark.h>

#include <vector>

#include <tbb/global_control.h>

#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/render/footprint_chain.h"
#include "tracer/render/integrator.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"
#include "tracer/geometry/specular.h"

namespace tt {
namespace {

const SceneDescription& mirror_sphere() {
  static const SceneDescription s = load_scene_file(std::string(TT_SOURCE_DIR) + "/scenes/mirror-sphere.json");
  return s;
}

struct HitSample {
  RayDifferential ray;
  RayCone cone;
  SurfaceHit hit;
};

// Camera rays through a 64 x 64 grid of the film and their first hits.
std::vector<HitSample> camera_hits(const SceneDescription& s, const EmbreeScene& geometry) {
  constexpr int kN = 64;
  Camera cam(s.camera, kN, kN);
  const RayCone cone = camera_ray_cone(s.camera, kN);
  std::vector<HitSample> out;
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      RayDifferential r = cam.generate(x + 0.5, y + 0.5);
      if (auto h = geometry.intersect(r.ray)) out.push_back({r, cone, *h});
    }
  return out;
}

void report_ns_per_ray(benchmark::State& state, size_t rays_per_iteration) {
  state.SetItemsProcessed(int64_t(state.iterations() * rays_per_iteration));
  state.counters["s/ray"] = benchmark::Counter(double(state.iterations() * rays_per_iteration),
                                               benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_FootprintAtHit(benchmark::State& state) {
  const FootprintMethod method = kAllFootprintMethods[size_t(state.range(0))];
  const SceneDescription& s = mirror_sphere();
  EmbreeScene geometry(s);
  const std::vector<std::unique_ptr<SurfaceTexture>> none;
  Integrator integrator(s, geometry, none, method);
  const auto hits = camera_hits(s, geometry);
  for (auto _ : state) {
    for (const HitSample& h : hits) {
      // The cones need no transferred differentials: the renderer would skip the transfer for them.
      const HitDifferentials diff =
          method == FootprintMethod::Differentials ? compute_differentials(h.ray, h.hit) : HitDifferentials{};
      benchmark::DoNotOptimize(integrator.footprint_at(h.ray, h.cone, h.hit, diff));
    }
  }
  report_ns_per_ray(state, hits.size());
}

void BM_BounceAtHit(benchmark::State& state) {
  const FootprintMethod method = kAllFootprintMethods[size_t(state.range(0))];
  const SceneDescription& s = mirror_sphere();
  EmbreeScene geometry(s);
  const auto hits = camera_hits(s, geometry);
  for (auto _ : state) {
    for (const HitSample& h : hits) {
      if (method == FootprintMethod::Differentials) {
        benchmark::DoNotOptimize(reflect_ray(h.ray, h.hit, compute_differentials(h.ray, h.hit), geometry.epsilon()));
      } else {
        benchmark::DoNotOptimize(reflect_ray_cone(h.cone, h.hit.t, mean_curvature(h.hit, h.ray.ray.d)));
      }
    }
  }
  report_ns_per_ray(state, hits.size());
}

void BM_Render(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  const SceneDescription& s = mirror_sphere();
  RenderOptions o = options_from_scene(s);
  o.width = o.height = 256;
  o.spp = 1;
  o.aovs = {};
  o.footprint = kAllFootprintMethods[size_t(state.range(0))];
  Renderer renderer(s, o);
  uint64_t rays = 0;
  for (auto _ : state) {
    RenderStats stats;
    benchmark::DoNotOptimize(renderer.run(&stats));
    rays += stats.rays;
  }
  state.counters["s/ray"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_FootprintAtHit)->ArgName("method")->DenseRange(0, 2);
BENCHMARK(BM_BounceAtHit)->ArgName("method")->DenseRange(0, 2);
BENCHMARK(BM_Render)->ArgName("method")->DenseRange(0, 2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tt

BENCHMARK_MAIN();
