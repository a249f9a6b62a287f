// Batched lookups (texture/batch/batch_lookup.h) against single lookups and OIIO, 1 thread, in one run, on the
// footprint sets of bench/lookup_sets.h (those of filters_bench). Results quoted in docs/simd.md from
//   build/bench/batch_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Rows:
//   lookups/FILTER/SET        TextureFilter::lookup per footprint (filters_bench's row, here for the ratio);
//   batch/FILTER/SET/PATH     lookup_batch on 1024 consecutive footprints a call, PATH scalar (the
//                             fallback loop), avx2 or avx512 (skipped when the CPU lacks it);
//   batch-tiled/FILTER/SET/PATH  the same for trilinear and aniso on levels in the tiled layout
//                             (texture/core/texel_layout.h), avx2 and avx512: the layout where lookups cost
//                             least arithmetic, so the lines a layout saves weigh most.
// items/s is lookups per second of this thread's CPU time (every row is one thread, and on a shared
// machine the wall clock also counts the time other processes had the core); every row walks its set in order from
// footprint 0 (the batch rows in whole chunks, leaving out the set's last partial chunk).
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/lookup_sets.h"
#include "texture/batch/batch_lookup.h"
#include "texture/filters/filter_registry.h"
#include "texture/core/texel_layout.h"

namespace tt {
namespace {

constexpr size_t kChunk = 1024;

const TextureFilter& filter(const std::string& name, TexelLayout layout = TexelLayout::RowMajor) {
  static std::vector<std::pair<std::string, std::unique_ptr<TextureFilter>>> made;
  const std::string key = name + "/" + std::string(to_string(layout));
  for (const auto& [k, f] : made)
    if (k == key) return *f;
  FilterOptions opt;
  opt.texel_layout = layout;
  made.emplace_back(key, make_filter(name, bench::white_noise_texture(), opt));
  return *made.back().second;
}

void single(benchmark::State& state, const std::string& name, const std::string& set) {
  const TextureFilter& f = filter(name);
  const std::vector<Footprint>& fps = bench::lookup_set(set);
  size_t at = 0;
  for (auto _ : state)
    for (size_t k = 0; k < kChunk; ++k) {
      benchmark::DoNotOptimize(f.lookup(fps[at], nullptr));
      if (++at == fps.size()) at = 0;
    }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
}

void batched(benchmark::State& state, const std::string& name, const std::string& set, SimdPath path,
             TexelLayout layout = TexelLayout::RowMajor) {
  if (!simd_path_supported(path)) {
    state.SkipWithError((std::string(to_string(path)) + " not available on this CPU").c_str());
    return;
  }
  const TextureFilter& f = filter(name, layout);
  const std::vector<Footprint>& fps = bench::lookup_set(set);
  std::vector<Texel> out(kChunk);
  size_t at = 0;
  for (auto _ : state) {  // a chunk that would run past the end starts over at 0
    if (at + kChunk > fps.size()) at = 0;
    f.lookup_batch(std::span<const Footprint>(fps.data() + at, kChunk), out, path);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    at += kChunk;
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
  state.counters["kernel"] = batch_has_kernel(f, path) ? 1.0 : 0.0;
}

[[maybe_unused]] const bool registered = [] {
  for (const char* set : {"plane", "shuffled", "isotropic"}) {
    const std::string s = set;
    for (const char* name : {"oiio-trilinear", "bilinear", "trilinear", "aniso", "sat"}) {
      const std::string n = name;
      benchmark::RegisterBenchmark(("lookups/" + n + "/" + s).c_str(),
                                   [n, s](benchmark::State& st) { single(st, n, s); });
      if (n.rfind("oiio", 0) == 0) continue;
      for (SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512})
        benchmark::RegisterBenchmark(("batch/" + n + "/" + s + "/" + std::string(to_string(p))).c_str(),
                                     [n, s, p](benchmark::State& st) { batched(st, n, s, p); });
    }
    for (const char* name : {"trilinear", "aniso"}) {
      const std::string n = name;
      for (SimdPath p : {SimdPath::Avx2, SimdPath::Avx512})
        benchmark::RegisterBenchmark(("batch-tiled/" + n + "/" + s + "/" + std::string(to_string(p))).c_str(),
                                     [n, s, p](benchmark::State& st) { batched(st, n, s, p, TexelLayout::Tiled); });
    }
  }
  return true;
}();

}  // namespace
}  // namespace tt

BENCHMARK_MAIN();
