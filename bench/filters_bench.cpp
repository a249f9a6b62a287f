// Lookups per second of every filter of the catalogue on the same three footprint sets, 1 and 2 threads,
// and the cost of the summed-area filters against footprint size. Results quoted in docs/filters.md from
//   build/bench/filters_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Sets (all on a 1024^2 white-noise texture, repeat wrap, default options):
//   plane      the receding plane of bench/oblique_plane.h (256 x 160 view), in scan order: neighbouring
//              lookups touch neighbouring texels, the cache-friendly case a renderer's tiles produce;
//   shuffled   the same footprints in a fixed random order: the same work without the locality;
//   isotropic  random uv, square footprints 0.5 .. 32 texels wide (log-uniform).
// Each iteration filters 1024 consecutive footprints of the set (a thread starts at its own offset), so
// items/s is lookups/s for each thread; the 2-thread rows report the total.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/oblique_plane.h"
#include "texture/filter_registry.h"

namespace tt {
namespace {

constexpr int kTex = 1024;
constexpr size_t kChunk = 1024;

TexturePtr texture() {
  static const TexturePtr tex = [] {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Image img(kTex, kTex);
    for (Texel& t : img.texels) t = Texel(u(rng), u(rng), u(rng), 1.0f);
    return make_texture(std::move(img), "white noise 1024^2");
  }();
  return tex;
}

// Filters are built once (rip-maps and tables are not part of a lookup's cost).
const TextureFilter& filter(const std::string& name) {
  static std::map<std::string, std::unique_ptr<TextureFilter>> made;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto& f = made[name];
  if (!f) f = make_filter(name, texture(), FilterOptions{});
  return *f;
}

const std::vector<Footprint>& footprint_set(const std::string& set) {
  static const std::vector<Footprint> plane = bench::ObliqueView{}.scan();
  static const std::vector<Footprint> shuffled = [] {
    std::vector<Footprint> s = plane;
    std::shuffle(s.begin(), s.end(), std::mt19937(9));
    return s;
  }();
  static const std::vector<Footprint> isotropic = [] {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Footprint> s(plane.size());
    for (Footprint& fp : s) {
      const double w = 0.5 * std::pow(64.0, u(rng)) / kTex;
      fp = {{u(rng), u(rng)}, {w, 0.0}, {0.0, w}};
    }
    return s;
  }();
  return set == "plane" ? plane : set == "shuffled" ? shuffled : isotropic;
}

void lookups(benchmark::State& state, const std::string& name, const std::string& set) {
  const TextureFilter& f = filter(name);
  const std::vector<Footprint>& fps = footprint_set(set);
  size_t at = (size_t(state.thread_index()) * fps.size() / 2) % fps.size();
  for (auto _ : state) {
    for (size_t k = 0; k < kChunk; ++k) {
      benchmark::DoNotOptimize(f.lookup(fps[at], nullptr));
      if (++at == fps.size()) at = 0;
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
}

// One square footprint of `side` texels at random uv: cost against size (sat must stay flat).
void by_size(benchmark::State& state, const std::string& name) {
  const TextureFilter& f = filter(name);
  const double w = double(state.range(0)) / kTex;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Footprint> fps(kChunk);
  for (Footprint& fp : fps) fp = {{u(rng), u(rng)}, {w, 0.0}, {0.0, w}};
  for (auto _ : state)
    for (const Footprint& fp : fps) benchmark::DoNotOptimize(f.lookup(fp, nullptr));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
  state.counters["texels"] = double(state.range(0) * state.range(0));
}

[[maybe_unused]] const bool registered = [] {
  for (const FilterEntry& e : filter_catalog())
    for (const char* set : {"plane", "shuffled", "isotropic"}) {
      const std::string name = e.name, s = set;
      benchmark::RegisterBenchmark(("lookups/" + name + "/" + s).c_str(),
                                   [name, s](benchmark::State& st) { lookups(st, name, s); })
          ->Threads(1)
          ->Threads(2)
          ->UseRealTime();
    }
  for (const char* name : {"sat", "sat-tent", "ewa", "trilinear"}) {
    const std::string n = name;
    benchmark::RegisterBenchmark(("size/" + n).c_str(), [n](benchmark::State& st) { by_size(st, n); })
        ->Arg(1)
        ->Arg(32)
        ->Arg(256);
  }
  return true;
}();

}  // namespace
}  // namespace tt

BENCHMARK_MAIN();
