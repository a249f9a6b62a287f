// Load-to-use latency of this machine's memory hierarchy, by pointer chasing: one 64-byte node a cache
// line, linked in one random cycle through a buffer of the given size, so each load's address depends on
// the previous load and no prefetcher can guess it. What the cache arguments of docs/cache.md rest on:
// the size where the latency jumps is the cache that really serves a core, whatever lscpu reports (a VM's
// CPUID can name a shared last level that other guests fill).
//   latency_bench --benchmark_filter=...   rows chase/KIB/HUGE: KIB the buffer in KiB, HUGE 1 to ask for
//                                          2 MiB pages (madvise), 0 for the default 4 KiB ones
// Counter latency: wall time per dependent load (real time: the chase never waits on anything else).
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

namespace {

struct alignas(64) Node {
  Node* next;
  char pad[56];
};

void chase(benchmark::State& state) {
  const size_t bytes = size_t(state.range(0)) << 10, n = bytes / sizeof(Node);
  constexpr size_t kHuge = size_t(2) << 20;
  const size_t alloc = (bytes + kHuge - 1) / kHuge * kHuge;
  Node* nodes = static_cast<Node*>(std::aligned_alloc(kHuge, alloc));
  if (!nodes) {
    state.SkipWithError("allocation failed");
    return;
  }
  if (state.range(1)) madvise(nodes, alloc, MADV_HUGEPAGE);
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
  for (size_t i = 0; i < n; ++i) nodes[order[i]].next = &nodes[order[(i + 1) % n]];
  Node* p = &nodes[order[0]];
  for (size_t i = 0; i < n; ++i) p = p->next;  // once round: pages touched, caches warm
  constexpr int64_t kSteps = 1 << 20;
  for (auto _ : state) {
    for (int64_t i = 0; i < kSteps; ++i) p = p->next;
    benchmark::DoNotOptimize(p);
  }
  state.counters["latency"] =  // seconds per load, printed with its SI prefix (n: ns)

      benchmark::Counter(double(state.iterations()) * double(kSteps),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  std::free(nodes);
}

[[maybe_unused]] const bool registered = [] {
  for (int64_t kib : {32, 256, 1024, 2048, 4096, 8192, 16384, 32768, 65536, 262144, 1048576})
    for (int64_t huge : {0, 1})
      benchmark::RegisterBenchmark("chase", chase)->Args({kib, huge})->UseRealTime()->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
