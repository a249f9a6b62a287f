// The renderer's throughput next to raw Embree on the same camera rays, 1 and 2 threads.
//
//   BM_Render/threads:T/packets:P  a 1-spp trilinear render of a textured plane filling the view (ambient
//                            light only, so every ray is a camera ray), scene and texture built beforehand;
//                            P = 1: camera rays in 8x8 blocks (RenderOptions::packets), 0: one at a time
//   BM_RawIntersect/threads:T rtcIntersect1 on exactly those camera rays (the same pixel-sample positions),
//                            tiled over TBB the same way, doing nothing with the hits
//   BM_RawIntersect16/threads:T the same rays through rtcIntersect16 (coherent flag) in the render's
//                            packets where AVX-512 is the SIMD path (8 x 8 blocks, two rows a packet),
//                            doing nothing with the hits
//   BM_RawIntersect8/threads:T  the same through rtcIntersect8, a row a packet (the render's packets where
//                            AVX-512 is not the SIMD path: EmbreeScene::packet_width)
// All report rays/s. docs/simd.md ("Packets") works out the ratio BM_Render / BM_RawIntersect and the
// render's 2-thread scaling from the medians, and holds them to their targets.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/gtc/matrix_transform.hpp>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/render/render.h"
#include "tracer/render/sampling.h"

namespace tt {
namespace {

constexpr int kW = 384, kH = 384;

SceneDescription plane_scene() {
  SceneDescription s;
  s.camera.eye = {0.0, 1.5, 2.5};
  s.camera.look_at = {0.0, 0.0, 0.0};
  s.camera.fov_deg = 50.0;
  TextureDesc t;
  t.kind = TextureDesc::Kind::GeneratedChecker;
  t.name = "checks";
  t.resolution = 512;
  t.checks = 16;
  s.textures.push_back(t);
  MaterialDesc m;
  m.texture = 0;
  s.materials.push_back(m);
  ShapeDesc q;
  q.kind = ShapeDesc::Kind::Quad;
  q.size = {40.0, 40.0};
  q.uv_scale = {10.0, 10.0};
  s.shapes.push_back(q);
  LightDesc amb;
  amb.kind = LightDesc::Kind::Ambient;
  s.lights.push_back(amb);
  return s;
}

RenderOptions bench_options(const SceneDescription& s) {
  RenderOptions o = options_from_scene(s);
  o.filter = "trilinear";
  o.width = kW;
  o.height = kH;
  o.spp = 1;
  o.aovs = {};
  return o;
}

void BM_Render(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  SceneDescription s = plane_scene();
  RenderOptions o = bench_options(s);
  o.packets = state.range(1) != 0;
  Renderer renderer(s, o);
  uint64_t rays = 0;
  for (auto _ : state) {
    RenderStats stats;
    benchmark::DoNotOptimize(renderer.run(&stats));
    rays += stats.rays;
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}

// The render's camera rays (1 spp, the same sample positions) as Embree rays, row by row.
std::vector<RTCRay> camera_rays(const SceneDescription& s) {
  Camera cam(s.camera, kW, kH);
  RenderOptions o = bench_options(s);
  std::vector<RTCRay> rays(size_t(kW) * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      glm::dvec2 p = pixel_sample(o.seed, x, y, 0, 1);
      Ray r = cam.generate(x + p.x, y + p.y).ray;
      RTCRay& e = rays[size_t(y) * kW + x];
      e = RTCRay{float(r.o.x), float(r.o.y), float(r.o.z), 0.0f, float(r.d.x), float(r.d.y),
                 float(r.d.z), 0.0f,         1e30f,        ~0u,  0u,           0u};
    }
  }
  return rays;
}

constexpr int kTile = 16;  // the render's tiles
constexpr int kBlock = 8;  // and its blocks, of kBlock * kBlock / W packets of width W (8 or 16)

// Runs trace_tile(ctx, x0, y0) over the render's tiles on TBB, timing whole passes over the image.
template <typename TraceTile>
void raw_bench(benchmark::State& state, RTCIntersectContextFlags flags, TraceTile trace_tile) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  const int tiles_x = kW / kTile, tiles = tiles_x * (kH / kTile);
  uint64_t traced = 0;
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), [&](const tbb::blocked_range<int>& range) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = flags;
      for (int tile = range.begin(); tile != range.end(); ++tile)
        trace_tile(ctx, (tile % tiles_x) * kTile, (tile / tiles_x) * kTile);
    });
    traced += uint64_t(kW) * kH;
  }
  state.counters["rays/s"] = benchmark::Counter(double(traced), benchmark::Counter::kIsRate);
}

void BM_RawIntersect(benchmark::State& state) {
  SceneDescription s = plane_scene();
  EmbreeScene scene(s);
  const std::vector<RTCRay> rays = camera_rays(s);
  raw_bench(state, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT, [&](RTCIntersectContext& ctx, int x0, int y0) {
    for (int y = y0; y < y0 + kTile; ++y) {
      for (int x = x0; x < x0 + kTile; ++x) {
        RTCRayHit rh;
        rh.ray = rays[size_t(y) * kW + x];
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene.handle(), &ctx, &rh);
        benchmark::DoNotOptimize(rh.hit.geomID);
      }
    }
  });
}

// The same rays in Embree packets of W (8 or 16), kBlock * kBlock / W a block, with the coherent flag.
template <int W>
void raw_packets(benchmark::State& state) {
  SceneDescription s = plane_scene();
  EmbreeScene scene(s);
  const std::vector<RTCRay> rays = camera_rays(s);
  alignas(64) int valid[W];
  std::fill(valid, valid + W, -1);
  raw_bench(state, RTC_INTERSECT_CONTEXT_FLAG_COHERENT, [&](RTCIntersectContext& ctx, int x0, int y0) {
    for (int by = y0; by < y0 + kTile; by += kBlock) {
      for (int bx = x0; bx < x0 + kTile; bx += kBlock) {
        for (int base = 0; base < kBlock * kBlock; base += W) {
          alignas(64) Packet<W> rh;
          for (int i = 0; i < W; ++i) {
            const int lane = base + i;
            set_packet_lane(rh.ray, i, rays[size_t(by + lane / kBlock) * kW + bx + lane % kBlock]);
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
          }
          PacketOf<W>::intersect(valid, scene.handle(), &ctx, &rh);
          benchmark::DoNotOptimize(rh.hit.geomID[0]);
        }
      }
    }
  });
}

void BM_RawIntersect8(benchmark::State& state) { raw_packets<8>(state); }
void BM_RawIntersect16(benchmark::State& state) { raw_packets<16>(state); }

BENCHMARK(BM_Render)
    ->ArgNames({"threads", "packets"})
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawIntersect)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawIntersect8)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawIntersect16)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tt

BENCHMARK_MAIN();
