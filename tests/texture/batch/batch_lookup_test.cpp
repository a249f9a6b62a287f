// lookup_batch against lookup, for every SIMD path this CPU has: random footprints mixed with the
// degenerate ones every filter must survive, batch sizes that are not multiples of the lane count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tests/support/special_values.h"
#include "texture/batch/batch_lookup.h"
#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"
#include "texture/prefilter/sat_table.h"

namespace tt {
namespace {

using test::kInf;
using test::kNaN;

// 67 x 45: odd sizes, so levels round down (67, 33, 16, 8, 4, 2, 1) and wrap at odd widths. `grid` 0:
// any float (the summed-area table stores double), 255 or 65535: values k / grid (uint32 / uint64 sums).
TexturePtr noise(int grid = 0, int w = 67, int h = 45) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  auto value = [&] { return grid ? float(std::round(u(rng) * grid) / grid) : u(rng); };
  Image img(w, h);
  for (Texel& t : img.texels) t = Texel(value(), value(), value(), value());
  return make_texture(std::move(img), "noise 67x45");
}

std::vector<Footprint> footprints() {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-3.0, 3.0), unit(0.0, 1.0);
  std::vector<Footprint> fps;
  for (int i = 0; i < 900; ++i) {  // widths 1e-4 .. 3 periods, any orientation, ratios up to 1000
    const double major = std::pow(10.0, -4.0 + 4.5 * unit(rng)), minor = major * std::pow(10.0, -3.0 * unit(rng));
    const double a = 6.283185307179586 * unit(rng);
    fps.push_back(
        {{u(rng), u(rng)}, {major * std::cos(a), major * std::sin(a)}, {-minor * std::sin(a), minor * std::cos(a)}});
  }
  // Widths of exactly 2^k level-0 texels (integer lods) and texel-centre coordinates.
  for (int k = 0; k < 8; ++k)
    fps.push_back({{(3 + 0.5) / 67, (7 + 0.5) / 45}, {std::ldexp(1.0, k) / 67, 0.0}, {0.0, 0.0}});
  const double odd[] = {0.0, kNaN, kInf, -kInf, 1e300, -1e300, 1e-300, 5e-324, 1e18, -1e-20, 1.0, -1.0, 0.5};
  for (double x : odd) {
    fps.push_back({{0.3, 0.7}, {x, 0.0}, {0.0, x}});      // J itself
    fps.push_back({{0.3, 0.7}, {0.01, x}, {x, 0.02}});    // one entry of J
    fps.push_back({{x, 0.7}, {0.01, 0.0}, {0.0, 0.01}});  // the coordinates
    fps.push_back({{0.3, x}, {0.0, 0.0}, {0.0, 0.0}});
    fps.push_back({{x, x}, {x, x}, {x, x}});
  }
  std::shuffle(fps.begin(), fps.end(), rng);
  return fps;
}

// The largest per-channel difference, in units of max(1, |scalar value|).
double worst(const std::vector<Texel>& a, const std::vector<Texel>& b) {
  double w = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 4; ++c)
      w = std::max(w, std::abs(double(a[i][c]) - b[i][c]) / std::max(1.0, std::abs(double(b[i][c]))));
  return w;
}

// Batches of 0, 1, 7, 17 and all footprints through `path` against lookup, within `tolerance` of
// max(1, |value|) per channel (0: the same bits).
void expect_matches(const TextureFilter& filter, const std::vector<Footprint>& fps, SimdPath path, double tolerance) {
  for (size_t n : {size_t(0), size_t(1), size_t(7), size_t(17), fps.size()}) {
    const std::span<const Footprint> in(fps.data(), n);
    std::vector<Texel> batched(n, Texel(-7.0f)), scalar(n);
    filter.lookup_batch(in, batched, path);
    for (size_t i = 0; i < n; ++i) scalar[i] = filter.lookup(fps[i], nullptr);
    EXPECT_LE(worst(batched, scalar), tolerance) << filter.name() << " " << to_string(path) << " n=" << n;
    if (tolerance == 0.0) {
      for (size_t i = 0; i < n; ++i) ASSERT_EQ(batched[i], scalar[i]) << filter.name() << " footprint " << i;
    }
  }
}

// Tolerances, from the contract in texture/batch/batch_lookup.h: bilinear, trilinear and aniso repeat the
// scalar arithmetic exactly (0; trilinear's lod is lod.h's log2_normal in both). sat interpolates the
// table at the corners where the scalar path sums integer boxes: the double means differ by ~1e-16 of the
// largest entry over the box area (< 1e-12 of a value for 67 x 45), so the float results differ by at
// most one rounding flip, one ulp (<= 2^-23 for |value| <= 1): 2^-22 leaves a factor 2.
double tolerance(std::string_view filter) {
  if (filter == "sat") return std::ldexp(1.0, -22);
  return 0.0;
}

class BatchLookup : public ::testing::TestWithParam<SimdPath> {};

TEST_P(BatchLookup, MatchesScalarLookup) {
  const SimdPath path = GetParam();
  if (!simd_path_supported(path)) GTEST_SKIP() << to_string(path) << " not available on this CPU";
  const std::vector<Footprint> fps = footprints();
  const TexturePtr tex = noise();
  for (const char* name : {"bilinear", "trilinear", "aniso", "sat"}) {
    const auto filter = make_filter(name, tex, FilterOptions{});
    EXPECT_TRUE(batch_has_kernel(*filter, path)) << name;
    expect_matches(*filter, fps, path, tolerance(name));
  }
  // sat on the table's other two storages (the noise above is Double).
  for (int grid : {255, 65535}) {
    const TexturePtr quantised = noise(grid);
    EXPECT_EQ(SummedAreaTable::choose_storage(quantised->base()), grid == 255 ? SatStorage::Sum32 : SatStorage::Sum64);
    const auto filter = make_filter("sat", quantised, FilterOptions{});
    EXPECT_TRUE(batch_has_kernel(*filter, path));
    expect_matches(*filter, fps, path, tolerance("sat"));
  }
}

// The footprints field by field (the renderer's lanes) give the interleaved batch's bits: whole blocks
// read in place from any offset (unaligned), the partial last one padded, other filters gathered.
TEST_P(BatchLookup, ColumnsGiveTheInterleavedBits) {
  const SimdPath path = GetParam();
  if (!simd_path_supported(path)) GTEST_SKIP() << to_string(path) << " not available on this CPU";
  const std::vector<Footprint> fps = footprints();
  std::vector<double> field[6];
  for (const Footprint& f : fps) {
    const double v[6] = {f.uv.x, f.uv.y, f.dx.x, f.dx.y, f.dy.x, f.dy.y};
    for (int k = 0; k < 6; ++k) field[k].push_back(v[k]);
  }
  const FootprintColumns all{field[0].data(), field[1].data(), field[2].data(),
                             field[3].data(), field[4].data(), field[5].data()};
  const TexturePtr tex = noise();
  for (const char* name : {"bilinear", "trilinear", "aniso", "sat", "ewa"}) {
    const auto filter = make_filter(name, tex, FilterOptions{});
    const tt::BatchLookup batch(*filter, path);
    for (size_t offset : {size_t(0), size_t(3)}) {
      for (size_t n : {size_t(0), size_t(1), size_t(7), size_t(16), size_t(17), size_t(64), fps.size() - offset}) {
        std::vector<Texel> by_columns(n, Texel(-7.0f)), interleaved(n, Texel(-9.0f));
        batch(all.from(offset), n, by_columns);
        batch(std::span<const Footprint>(fps.data() + offset, n), interleaved);
        for (size_t i = 0; i < n; ++i)  // bits, not ==: -0 and +0 must not pass for each other
          ASSERT_EQ(std::memcmp(&by_columns[i], &interleaved[i], sizeof(Texel)), 0)
              << name << " offset " << offset << " n=" << n << " item " << i;
      }
    }
    std::vector<Texel> two(2);
    EXPECT_THROW(batch(all, 3, two), Error) << name;
  }
}

// One-level and one-texel-wide textures: the pyramid's 1-texel levels, wrap at width 1, a single level.
TEST_P(BatchLookup, MatchesScalarLookupOnTinyTextures) {
  const SimdPath path = GetParam();
  if (!simd_path_supported(path)) GTEST_SKIP() << to_string(path) << " not available on this CPU";
  const std::vector<Footprint> fps = footprints();
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{13, 1}, std::pair{2, 2}}) {
    const TexturePtr tex = noise(0, w, h);
    for (const char* name : {"bilinear", "trilinear", "aniso", "sat"}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
      const auto filter = make_filter(name, tex, FilterOptions{});
      EXPECT_TRUE(batch_has_kernel(*filter, path)) << name;
      expect_matches(*filter, fps, path, tolerance(name));
    }
  }
}

// Tiled levels go through the kernels, whose tiled addresses must be Image::index's: the same bits as the
// scalar lookup on the tiled pyramid and as the batch on the row-major one. Sizes with partial tiles
// (67 x 45: levels 67 .. 1 wide, padded to 72 .. 8), one tile, a column, a row and one texel.
TEST_P(BatchLookup, TiledLevelsTakeTheKernelWithTheSameBits) {
  const SimdPath path = GetParam();
  if (!simd_path_supported(path)) GTEST_SKIP() << to_string(path) << " not available on this CPU";
  const std::vector<Footprint> fps = footprints();
  FilterOptions tiled;
  tiled.texel_layout = TexelLayout::Tiled;
  for (auto [w, h] : {std::pair{67, 45}, std::pair{8, 8}, std::pair{1, 9}, std::pair{13, 1}, std::pair{1, 1}}) {
    const TexturePtr tex = noise(0, w, h);
    for (const char* name : {"trilinear", "aniso"}) {
      SCOPED_TRACE(std::string(name) + " " + std::to_string(w) + "x" + std::to_string(h));
      const auto filter = make_filter(name, tex, tiled), row = make_filter(name, tex, FilterOptions{});
      EXPECT_TRUE(batch_has_kernel(*filter, path));
      expect_matches(*filter, fps, path, 0.0);
      std::vector<Texel> a(fps.size()), b(fps.size());
      filter->lookup_batch(fps, a, path);
      row->lookup_batch(fps, b, path);
      ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Texel)), 0);
    }
  }
}

// Storage and wrap modes without a kernel take the scalar loop: the same bits.
TEST_P(BatchLookup, FallsBackForOtherFormatsAndWraps) {
  const SimdPath path = GetParam();
  if (!simd_path_supported(path)) GTEST_SKIP() << to_string(path) << " not available on this CPU";
  const std::vector<Footprint> fps = footprints();
  FilterOptions clamp;
  clamp.wrap = {Wrap::Clamp, Wrap::Repeat};
  FilterOptions half;
  half.texel_format = TexelFormat::Half;
  FilterOptions tiled_half = half;
  tiled_half.texel_layout = TexelLayout::Tiled;
  const TexturePtr tex = noise();
  for (const FilterOptions& opt : {clamp, half, tiled_half})
    for (const char* name : {"trilinear", "aniso"}) {
      const auto filter = make_filter(name, tex, opt);
      EXPECT_FALSE(batch_has_kernel(*filter, path)) << name;
      std::vector<Texel> batched(fps.size());
      filter->lookup_batch(fps, batched, path);
      for (size_t i = 0; i < fps.size(); ++i)
        ASSERT_EQ(batched[i], filter->lookup(fps[i], nullptr)) << name << " " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, BatchLookup, ::testing::Values(SimdPath::Avx2, SimdPath::Avx512),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(BatchLookupApi, RejectsMismatchedSpansAndNamesPaths) {
  const auto filter = make_filter("trilinear", noise(), FilterOptions{});
  std::vector<Footprint> fps(3);
  std::vector<Texel> out(2);
  EXPECT_THROW(filter->lookup_batch(fps, out, SimdPath::Scalar), Error);
  for (SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512}) EXPECT_EQ(parse_simd_path(to_string(p)), p);
  EXPECT_FALSE(parse_simd_path("sse9").has_value());
  EXPECT_TRUE(simd_path_supported(SimdPath::Scalar));
  EXPECT_TRUE(simd_path_supported(active_simd_path()));
}

}  // namespace
}  // namespace tt
