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
//
// Cache behaviour (docs/cache.md): every lookups/ row also reports reads/lookup and lines/lookup, the texel
// (or table node) reads and distinct 64-byte cache lines per lookup, counted once over the whole set in
// counting mode (texture/measure/counted_lookup.h), outside the timed loop. lookups-tiled/ rows are the same
// filters on pyramid / rip-map levels in the tiled layout (texture/core/texel_layout.h).
//
// Texel storage formats (docs/cache.md): lookups-format/FILTER/SET/FORMAT rows are trilinear, aniso and
// ewa with pyramid levels in float32, half and srgb8 (texture/core/texel_format.h), one thread, side by side.
// Besides reads and lines they report `bytes` (the pyramid) and the colour error of the format against
// float32 storage over the whole set: `rmse` and `max_abs` over R, G, B of every lookup (not timed).
//   filters_bench --workload=FILTER,SET,LAYOUT,FIRST,COUNT
// (repeatable) is the fixed workload bench/cache_measure.sh runs under valgrind's cache simulator: it builds
// the filter, counts and prints reads and lines of footprints FIRST..FIRST+COUNT-1 of SET, then, per
// workload, evicts the caches, filters the COUNT footprints before FIRST (wrapping round the set; the
// warm-up) and FIRST..FIRST+COUNT-1 (the measured pass) inside run_workload. Under callgrind
// (--instr-atstart=no --collect-atstart=no) the simulator starts after all building and counting, and each
// pass is a dump of its own ("cold SPEC", "warm SPEC"): the texture and structures are built uninstrumented.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <benchmark/benchmark.h>
#include <cstdio>

#include "bench/lookup_sets.h"
#include "texture/measure/counted_lookup.h"
#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"

// Callgrind's client requests (no-ops outside valgrind); the build never needs valgrind's headers.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#define CALLGRIND_DUMP_STATS_AT(name)
#endif

namespace tt {
namespace {

constexpr int kTex = bench::kSetTexture;
constexpr size_t kChunk = 1024;

const TextureFilter& filter(const std::string& name, TexelLayout layout = TexelLayout::RowMajor,
                            TexelFormat format = TexelFormat::Float32) {
  return bench::cached_filter(bench::white_noise_texture(), name, layout, format);
}

// "ratioK" (cache measurement only): random uv, random orientation, minor axis 2 texels, major 2K texels.
const std::vector<Footprint>& ratio_set(int ratio) {
  static std::map<int, std::vector<Footprint>> made;
  std::vector<Footprint>& s = made[ratio];
  if (!s.empty()) return s;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  s.resize(8192);
  for (Footprint& fp : s) {
    const double a = 6.283185307179586 * u(rng), minor = 2.0 / kTex, major = minor * ratio;
    fp = {{u(rng), u(rng)}, {major * std::cos(a), major * std::sin(a)}, {-minor * std::sin(a), minor * std::cos(a)}};
  }
  return s;
}

const std::vector<Footprint>& footprint_set(const std::string& set) {
  if (set.rfind("ratio", 0) == 0) return ratio_set(std::stoi(set.substr(5)));
  return bench::lookup_set(set);
}

// Reads and distinct cache lines per lookup over the whole set (counting mode; not timed). Counted once per
// filter and set: Google Benchmark runs the function once per repetition and more to size the loop.
void count_lines(benchmark::State& state, const TextureFilter& f, const std::vector<Footprint>& fps) {
  if (!f.counts_reads() || state.thread_index() != 0) return;
  static std::map<std::pair<const TextureFilter*, const void*>, std::pair<double, double>> counted;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto [it, fresh] = counted.try_emplace({&f, &fps});
  if (fresh) {
    double reads = 0.0, lines = 0.0;
    for (const Footprint& fp : fps) {
      LookupStats st;
      counted_lookup(f, fp, st);
      reads += double(st.reads);
      lines += double(st.cache_lines);
    }
    it->second = {reads / double(fps.size()), lines / double(fps.size())};
  }
  state.counters["reads/lookup"] = it->second.first;
  state.counters["lines/lookup"] = it->second.second;
}

void lookups(benchmark::State& state, const std::string& name, const std::string& set,
             TexelLayout layout = TexelLayout::RowMajor, TexelFormat format = TexelFormat::Float32) {
  const TextureFilter& f = filter(name, layout, format);
  const std::vector<Footprint>& fps = footprint_set(set);
  count_lines(state, f, fps);
  size_t at = (size_t(state.thread_index()) * fps.size() / 2) % fps.size();
  for (auto _ : state) {
    for (size_t k = 0; k < kChunk; ++k) {
      benchmark::DoNotOptimize(f.lookup(fps[at], nullptr));
      if (++at == fps.size()) at = 0;
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
}

// The colour error of `format` storage against float32 storage, every lookup of the set compared channel
// by channel (R, G, B; alpha is 1 in the texture and exact in every format). Once per row, not timed.
void format_error(benchmark::State& state, const std::string& name, const std::string& set, TexelFormat format) {
  if (state.thread_index() != 0) return;
  static std::map<std::tuple<std::string, std::string, TexelFormat>, std::pair<double, double>> measured;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto [it, fresh] = measured.try_emplace({name, set, format});
  if (fresh) {
    const TextureFilter &f = filter(name, TexelLayout::RowMajor, format), &ref = filter(name);
    double sq = 0.0, worst = 0.0;
    const std::vector<Footprint>& fps = footprint_set(set);
    for (const Footprint& fp : fps) {
      const Texel a = f.lookup(fp, nullptr), b = ref.lookup(fp, nullptr);
      for (int c = 0; c < 3; ++c) {
        const double d = double(a[c]) - double(b[c]);
        sq += d * d;
        worst = std::max(worst, std::abs(d));
      }
    }
    it->second = {std::sqrt(sq / (3.0 * double(fps.size()))), worst};
  }
  state.counters["rmse"] = it->second.first;
  state.counters["max_abs"] = it->second.second;
  state.counters["bytes"] = double(filter(name, TexelLayout::RowMajor, format).bytes());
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
  // The filters that read pyramid or rip-map levels, in the tiled layout (one thread: a layout changes
  // what one lookup touches, not how threads share).
  for (const char* name : {"mip-nearest", "trilinear", "aniso", "ewa", "ripmap"})
    for (const char* set : {"plane", "shuffled", "isotropic"}) {
      const std::string n = name, s = set;
      benchmark::RegisterBenchmark(("lookups-tiled/" + n + "/" + s).c_str(), [n, s](benchmark::State& st) {
        lookups(st, n, s, TexelLayout::Tiled);
      })->UseRealTime();
    }
  // Texel storage formats, one thread: float32 rows registered beside half and srgb8 so that one run
  // (--benchmark_enable_random_interleaving) measures them side by side.
  for (const char* name : {"trilinear", "aniso", "ewa"})
    for (const char* set : {"plane", "shuffled"})
      for (TexelFormat format : {TexelFormat::Float32, TexelFormat::Half, TexelFormat::Srgb8}) {
        const std::string n = name, s = set;
        benchmark::RegisterBenchmark(("lookups-format/" + n + "/" + s + "/" + std::string(to_string(format))).c_str(),
                                     [n, s, format](benchmark::State& st) {
                                       format_error(st, n, s, format);
                                       lookups(st, n, s, TexelLayout::RowMajor, format);
                                     })
            ->UseRealTime();
      }
  // The anisotropy sets of the cache measurement (bench/cache_measure.sh), one thread, both layouts.
  for (const char* name : {"trilinear", "ripmap", "sat", "aniso", "ewa"})
    for (const char* set : {"ratio1", "ratio4", "ratio16"}) {
      const std::string n = name, s = set;
      benchmark::RegisterBenchmark(("lookups/" + n + "/" + s).c_str(),
                                   [n, s](benchmark::State& st) { lookups(st, n, s); })
          ->Threads(1)
          ->UseRealTime();
      if (n == "sat") continue;  // reads its tables, not pyramid levels
      benchmark::RegisterBenchmark(("lookups-tiled/" + n + "/" + s).c_str(), [n, s](benchmark::State& st) {
        lookups(st, n, s, TexelLayout::Tiled);
      })->UseRealTime();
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

// Not inlined, so a profile of the workload shows the lookups apart from their set-up.
[[gnu::noinline]] double run_workload(const TextureFilter& f, const std::vector<Footprint>& fps) {
  double sum = 0.0;
  for (const Footprint& fp : fps) sum += double(f.lookup(fp, nullptr).r);
  return sum;
}

// Footprints first, first + 1, ... (count of them, wrapping round the set), copied so that both passes
// walk a contiguous array as the timed loop does.
std::vector<Footprint> window(const std::vector<Footprint>& fps, size_t first, size_t count) {
  std::vector<Footprint> out;
  for (size_t k = 0; k < count; ++k) out.push_back(fps[(first + k) % fps.size()]);
  return out;
}

struct Workload {
  std::string spec;  // FILTER,SET,LAYOUT
  const TextureFilter* filter;
  const std::vector<Footprint>* fps;
  size_t first, count;
};

// Reads one line of every 64-byte block of 64 MiB, twice any last-level cache here: what the previous
// workload left in the (simulated) caches is evicted, so each workload starts cold.
[[gnu::noinline]] void evict_caches() {
  static std::vector<unsigned char> junk(size_t(64) << 20, 1);
  unsigned sum = 0;
  for (size_t i = 0; i < junk.size(); i += 64) sum += junk[i];
  benchmark::DoNotOptimize(sum);
}

// --workload=FILTER,SET,LAYOUT,FIRST,COUNT (repeatable): see the top of the file. Returns false if absent.
bool workload(int argc, char** argv) {
  const std::string flag = "--workload=";
  std::vector<Workload> todo;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind(flag, 0) != 0) continue;
    std::vector<std::string> parts;
    std::stringstream ss(a.substr(flag.size()));
    for (std::string p; std::getline(ss, p, ',');) parts.push_back(p);
    if (parts.size() != 5) throw Error("--workload: expected FILTER,SET,LAYOUT,FIRST,COUNT, got '" + a + "'");
    const auto layout = parse_texel_layout(parts[2]);
    if (!layout) throw Error("--workload: unknown layout '" + parts[2] + "' (valid: row, tiled)");
    const std::vector<Footprint>& fps = footprint_set(parts[1]);
    todo.push_back({parts[0] + "," + parts[1] + "," + parts[2], &filter(parts[0], *layout), &fps,
                    std::stoul(parts[3]) % fps.size(), std::min(size_t(std::stoul(parts[4])), fps.size())});
  }
  if (todo.empty()) return false;
  // Everything built and counted before the simulator starts (under valgrind: uninstrumented).
  for (const Workload& w : todo) {
    double reads = 0.0, lines = 0.0;
    for (size_t k = 0; k < w.count; ++k) {
      LookupStats st;
      counted_lookup(*w.filter, (*w.fps)[(w.first + k) % w.fps->size()], st);
      reads += double(st.reads);
      lines += double(st.cache_lines);
    }
    std::printf("%s: lookups %zu reads/lookup %.4f lines/lookup %.4f\n", w.spec.c_str(), w.count,
                reads / double(w.count), lines / double(w.count));
  }
  std::fflush(stdout);
  CALLGRIND_START_INSTRUMENTATION;
  for (const Workload& w : todo) {
    // The measured pass after a warm-up over other footprints: the steady state lookups/s run in (the
    // timed loop never starts cold), without the measured lookups finding their own texels cached. The
    // footprint arrays are made under the simulator, so it sees them as the timed loop's caches do.
    evict_caches();
    const std::vector<Footprint> measured = window(*w.fps, w.first, w.count),
                                 warm = window(*w.fps, w.first + w.fps->size() - w.count, w.count);
    const std::string cold_name = "cold " + w.spec, warm_name = "warm " + w.spec;  // live until the dumps
    CALLGRIND_TOGGLE_COLLECT;
    double sum = run_workload(*w.filter, warm);
    CALLGRIND_DUMP_STATS_AT(cold_name.c_str());
    sum += run_workload(*w.filter, measured);
    CALLGRIND_DUMP_STATS_AT(warm_name.c_str());
    CALLGRIND_TOGGLE_COLLECT;
    benchmark::DoNotOptimize(sum);
  }
  return true;
}

}  // namespace tt

int main(int argc, char** argv) {
  if (tt::workload(argc, argv)) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
