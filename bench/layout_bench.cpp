// Row-major against tiled levels where the layout should matter most: scattered lookups on a texture far
// larger than the caches. filters_bench's sets use a 1024^2 texture, whose pyramid (21 MiB) can sit in a
// server's L3 (32 MiB on the machine of docs/cache.md, "Beyond the caches"), where a scattered lookup waits
// on L3 and the tiled layout saves little. Here the texture is 4096^2 (a 341 MiB pyramid, ten times such
// an L3) and every footprint is 1 to 2 texels wide, so trilinear and ewa read levels 0 and 1 at random
// places: each lookup waits on DRAM and on the TLB, and what a layout saves in lines (2 x 2 blocks a line)
// and pages (a bilinear read's two rows in one 1 KiB tile instead of two rows 64 KiB apart) shows, and what
// the smaller texel storages save in bytes.
// A second set, `shuffled`, is filters_bench's shuffled set with its footprints scaled to the same size in
// texels as there (see shuffled_plane).
//   layout_bench --benchmark_filter=...   rows {scattered,shuffled}/{trilinear,ewa}/{row,tiled}/
//                                         {float32,half,srgb8}, one thread, items/s
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/lookup_sets.h"
#include "texture/filters/filter_registry.h"

namespace tt {
namespace {

constexpr int kTex = 4096;
constexpr size_t kChunk = 1024;

TexturePtr big_noise() {
  static const TexturePtr tex = bench::make_white_noise(kTex);
  return tex;
}

// Random uv, random orientation, axes 1 to 2 texels of level 0: lod in [0, 1].
const std::vector<Footprint>& scattered() {
  static const std::vector<Footprint> s = [] {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Footprint> out(1 << 16);
    for (Footprint& fp : out) {
      const double a = 6.283185307179586 * u(rng), w = (1.0 + u(rng)) / kTex;
      fp = {{u(rng), u(rng)}, {w * std::cos(a), w * std::sin(a)}, {-w * std::sin(a), w * std::cos(a)}};
    }
    return out;
  }();
  return s;
}

// filters_bench's shuffled set (the receding plane's footprints in random order) with every Jacobian scaled
// by 1024 / 4096: each footprint covers the texels it covers on the 1024^2 texture, so the lookups read
// the levels of the same size in texels, but here four times wider and taller than filters_bench's.
const std::vector<Footprint>& shuffled_plane() {
  static const std::vector<Footprint> s = [] {
    std::vector<Footprint> out = bench::lookup_set("shuffled");
    const double k = double(bench::kSetTexture) / kTex;
    for (Footprint& fp : out) {
      fp.dx *= k;
      fp.dy *= k;
    }
    return out;
  }();
  return s;
}

void lookups(benchmark::State& state, const std::string& set, const std::string& name, TexelLayout layout,
             TexelFormat format) {
  // Built on first use and kept: each pyramid copy of the 4096^2 texture is 341 MiB in float32.
  const TextureFilter& f = bench::cached_filter(big_noise(), name, layout, format);
  const std::vector<Footprint>& fps = set == "scattered" ? scattered() : shuffled_plane();
  size_t at = 0;
  for (auto _ : state) {
    float sum = 0.0f;
    for (size_t k = 0; k < kChunk; ++k) sum += f.lookup(fps[(at + k) % fps.size()]).r;
    at += kChunk;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kChunk));
}

const bool registered = [] {
  for (const std::string set : {"scattered", "shuffled"}) {
    for (const char* name : {"trilinear", "ewa"}) {
      for (TexelLayout layout : {TexelLayout::RowMajor, TexelLayout::Tiled}) {
        for (TexelFormat format : {TexelFormat::Float32, TexelFormat::Half, TexelFormat::Srgb8}) {
          const std::string row =
              set + "/" + name + "/" + std::string(to_string(layout)) + "/" + std::string(to_string(format));
          benchmark::RegisterBenchmark(row.c_str(),
                                       [=](benchmark::State& s) { lookups(s, set, name, layout, format); });
        }
      }
    }
  }
  return true;
}();

}  // namespace
}  // namespace tt

BENCHMARK_MAIN();
