#include "texture/batch/batch_lookup.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "texture/filters/aniso_filter.h"
#include "texture/filters/basic_filters.h"
#include "texture/core/error.h"
#include "texture/filters/sat_filter.h"
#include "texture/simd/kernels.h"

namespace tt {
namespace {

// The kernels read footprints as 6 consecutive doubles and write texels as 4 consecutive floats.
static_assert(sizeof(Footprint) == 6 * sizeof(double) && offsetof(Footprint, dx) == 2 * sizeof(double) &&
              offsetof(Footprint, dy) == 4 * sizeof(double));
static_assert(sizeof(Texel) == 4 * sizeof(float));

struct Kernels {
  void (*footprints)(const simd::PyramidView&, const double*, size_t, float*);
  void (*fields)(const simd::PyramidView&, const simd::FootprintFields&, size_t, float*);
  void (*at_lod)(const simd::PyramidView&, const double*, const double*, const double*, size_t, float*);
  void (*sat)(const simd::SatView&, const double*, const double*, const double*, const double*, size_t, float*);
};

const Kernels* kernels(SimdPath path) {
#if TT_X86_KERNELS
  // sat's kernel works on one item's 4 channels (256 bits): the same for both paths.
  static const Kernels avx2{simd::trilinear_footprints_avx2, simd::trilinear_fields_avx2, simd::trilinear_at_lod_avx2,
                            simd::sat_boxes_avx2};
  static const Kernels avx512{simd::trilinear_footprints_avx512, simd::trilinear_fields_avx512,
                              simd::trilinear_at_lod_avx512, simd::sat_boxes_avx2};
  if (path == SimdPath::Avx2) return &avx2;
  if (path == SimdPath::Avx512) return &avx512;
#else
  (void)path;
#endif
  return nullptr;
}

// The tiled address the kernels compute (texture/simd/trilinear_kernel.inc: tiled_row, tiled_col) is this
// layout's, with the tile side written out.
static_assert(kTileShift == 3, "the trilinear kernels' tiled addressing assumes 8 x 8 tiles");

// What the kernels read (texture/simd/kernels.h): float32 RGBA, < 2^31 stored texels, row-major without
// padding or tiled with whole tiles (the padding with_layout adds, texture/image/image.h).
bool kernel_storage(const Image& img) {
  if (img.format != TexelFormat::Float32 || img.width <= 0 || img.height <= 0 || img.texels.size() >= (size_t(1) << 31))
    return false;
  if (img.layout == TexelLayout::RowMajor) return img.texels.size() == img.texel_count();
  return img.tiles_x == tiles_for(img.width) &&
         img.texels.size() == size_t(img.tiles_x) * size_t(tiles_for(img.height)) * size_t(kTileSide * kTileSide);
}

bool repeat(WrapMode w) { return w.u == Wrap::Repeat && w.v == Wrap::Repeat; }

// The levels a kernel reads, with their storage checked; `ok` false: use the scalar loop.
struct View {
  std::array<simd::LevelView, 32> levels;
  simd::PyramidView p{};  // p.levels is set by pyramid(): a View is copied, its array moves with it
  bool ok = false;

  simd::PyramidView pyramid() const {
    simd::PyramidView q = p;
    q.levels = levels.data();
    return q;
  }

  // Appends a level if the kernels can read it: their storage, and the size they derive from level 0's.
  bool add(const Image& img) {
    const int32_t tiled = img.layout == TexelLayout::Tiled;
    if (p.count == 0) p.width = img.width, p.height = img.height, p.tiled = tiled;
    if (!kernel_storage(img) || tiled != p.tiled || img.width != std::max(1, p.width >> p.count) ||
        img.height != std::max(1, p.height >> p.count))
      return false;
    levels[size_t(p.count++)] = {reinterpret_cast<const float*>(img.texels.data()), img.width, img.height};
    return true;
  }
  View() = default;
  explicit View(const Image& img, WrapMode wrap) {
    ok = repeat(wrap) && add(img);
  }
  View(const MipPyramid& pyr, WrapMode wrap) {
    ok = repeat(wrap) && pyr.levels() <= 32;
    for (int i = 0; ok && i < pyr.levels(); ++i) ok = add(pyr.level(i));
  }
};

// The view lookup_batch would use for `f`, if it has a kernel.
std::optional<View> kernel_view(const TextureFilter& f) {
  if (const auto* b = dynamic_cast<const BilinearFilter*>(&f)) return View(b->image(), b->wrap());
  if (const auto* t = dynamic_cast<const TrilinearFilter*>(&f)) return View(t->pyramid(), t->wrap());
  if (const auto* a = dynamic_cast<const AnisoFilter*>(&f))
    return View(a->trilinear().pyramid(), a->trilinear().wrap());
  return std::nullopt;
}

// The sat kernel's view of the filter's table; nullopt for a storage it does not read (Float32, or
// Sum64 entries beyond 2^52, which its integer-to-double conversion needs).
std::optional<simd::SatView> sat_view(const SatFilter& f) {
  const SummedAreaTable& t = f.table();
  simd::SatView v{t.nodes(), 0, t.width(), t.height(), t.scale(), {0.0, 0.0, 0.0, 0.0}};
  for (int c = 0; c < 4; ++c) v.offset[c] = t.offset()[c];
  switch (t.storage()) {
    case SatStorage::Sum32: v.kind = 0; break;
    case SatStorage::Sum64:
      if (65535.0 * double(t.width()) * double(t.height()) >= 4503599627370496.0) return std::nullopt;
      v.kind = 1;
      break;
    case SatStorage::Double: v.kind = 2; break;
    case SatStorage::Float32: return std::nullopt;
  }
  return v;
}

void scalar_loop(const TextureFilter& f, std::span<const Footprint> fps, std::span<Texel> out) {
  for (size_t i = 0; i < fps.size(); ++i) out[i] = f.lookup(fps[i], nullptr);
}

// Aniso: the probes of a run of footprints (AnisoFilter::probes, the scalar plan) go through the
// trilinear-at-lod kernel together, then each footprint averages its own in double, in probe order.
void aniso_batch(const AnisoFilter& f, const simd::PyramidView& view, const Kernels& k,
                 std::span<const Footprint> fps, std::span<Texel> out) {
  constexpr size_t kRun = 256;  // footprints a run: its probes stay in L1 / L2
  std::vector<double> u, v, lod;
  std::vector<Texel> probe_out;
  std::array<int, kRun> count{};
  for (size_t first = 0; first < fps.size(); first += kRun) {
    const size_t n = std::min(kRun, fps.size() - first);
    u.clear(), v.clear(), lod.clear();
    for (size_t i = 0; i < n; ++i) {
      const Footprint& fp = fps[first + i];
      const AnisoFilter::Probes pr = f.probes(fp);
      count[i] = pr.n;
      for (int j = 0; j < pr.n; ++j) {
        const glm::dvec2 uv = pr.n == 1 ? fp.uv : AnisoFilter::probe_uv(fp, pr, j);
        u.push_back(uv.x), v.push_back(uv.y), lod.push_back(pr.lod);
      }
    }
    probe_out.resize(u.size());
    k.at_lod(view, u.data(), v.data(), lod.data(), u.size(), reinterpret_cast<float*>(probe_out.data()));
    const Texel* r = probe_out.data();
    for (size_t i = 0; i < n; ++i) {
      if (count[i] == 1) {
        out[first + i] = *r++;
        continue;
      }
      glm::dvec4 sum(0.0);
      for (int j = 0; j < count[i]; ++j) sum += glm::dvec4(*r++);
      out[first + i] = Texel(sum / double(count[i]));
    }
  }
}

// Sat: each footprint's rectangle from footprint_rect (the scalar filter's), the boxes inside the
// table's [0, W] x [0, H] through the kernel, the rest (across a wrap boundary, NaN or infinite J)
// through lookup.
void sat_batch(const SatFilter& f, const simd::SatView& view, const Kernels& k, std::span<const Footprint> fps,
               std::span<Texel> out) {
  constexpr size_t kRun = 256;
  std::array<double, kRun> x1, x2, y1, y2;
  std::array<size_t, kRun> at;
  std::array<Texel, kRun> means;
  for (size_t first = 0; first < fps.size(); first += kRun) {
    const size_t n = std::min(kRun, fps.size() - first);
    size_t m = 0;
    for (size_t i = first; i < first + n; ++i) {
      const TexelRect r = footprint_rect(fps[i], view.width, view.height, f.wrap(), 0.5);
      const double a = r.cx - r.hx, b = r.cx + r.hx, c = r.cy - r.hy, d = r.cy + r.hy;
      if (r.finite && a >= 0.0 && b <= view.width && c >= 0.0 && d <= view.height) {
        x1[m] = a, x2[m] = b, y1[m] = c, y2[m] = d, at[m++] = i;
      } else {
        out[i] = f.lookup(fps[i], nullptr);
      }
    }
    k.sat(view, x1.data(), x2.data(), y1.data(), y2.data(), m, reinterpret_cast<float*>(means.data()));
    for (size_t j = 0; j < m; ++j) out[at[j]] = means[j];
  }
}

}  // namespace

bool batch_has_kernel(const TextureFilter& filter, SimdPath path) {
  if (path == SimdPath::Scalar || !simd_path_supported(path)) return false;
  if (const auto* s = dynamic_cast<const SatFilter*>(&filter)) return sat_view(*s).has_value();
  const auto view = kernel_view(filter);
  return view && view->ok;
}

// What a BatchLookup decided at construction.
struct BatchLookup::Plan {
  enum class Kind { Scalar, Sat, Aniso, Footprints };
  const TextureFilter* filter = nullptr;
  const Kernels* kernels = nullptr;
  Kind kind = Kind::Scalar;
  View view{};              // Aniso, Footprints; view.p.levels points into view.levels (the plan never moves)
  simd::SatView sat{};      // Sat
};

BatchLookup::BatchLookup(const TextureFilter& filter, SimdPath path) {
  if (!simd_path_supported(path))
    throw Error("lookup_batch: SIMD path '" + std::string(to_string(path)) + "' is not supported by this CPU or build");
  auto plan = std::make_unique<Plan>();
  plan->filter = &filter;
  plan->kernels = kernels(path);
  const Kernels* k = plan->kernels;
  if (const auto* s = dynamic_cast<const SatFilter*>(&filter); s && k) {
    if (const auto sv = sat_view(*s)) {
      plan->kind = Plan::Kind::Sat;
      plan->sat = *sv;
    }
  } else if (auto view = k ? kernel_view(filter) : std::nullopt; view && view->ok) {
    plan->view = *view;
    plan->view.p = plan->view.pyramid();
    plan->kind = dynamic_cast<const AnisoFilter*>(&filter) ? Plan::Kind::Aniso : Plan::Kind::Footprints;
  }
  plan_ = std::move(plan);
}

BatchLookup::~BatchLookup() = default;
BatchLookup::BatchLookup(BatchLookup&&) noexcept = default;

void BatchLookup::operator()(std::span<const Footprint> fps, std::span<Texel> out) const {
  if (out.size() != fps.size())
    throw Error("lookup_batch: " + std::to_string(fps.size()) + " footprints but room for " +
                std::to_string(out.size()) + " results (expected equal sizes)");
  const Plan& p = *plan_;
  if (fps.empty()) return;
  switch (p.kind) {
    case Plan::Kind::Scalar: return scalar_loop(*p.filter, fps, out);
    case Plan::Kind::Sat: return sat_batch(static_cast<const SatFilter&>(*p.filter), p.sat, *p.kernels, fps, out);
    case Plan::Kind::Aniso:
      return aniso_batch(static_cast<const AnisoFilter&>(*p.filter), p.view.p, *p.kernels, fps, out);
    case Plan::Kind::Footprints:
      return p.kernels->footprints(p.view.p, reinterpret_cast<const double*>(fps.data()), fps.size(),
                                   reinterpret_cast<float*>(out.data()));
  }
}

void BatchLookup::operator()(const FootprintColumns& fps, size_t n, std::span<Texel> out) const {
  if (out.size() != n)
    throw Error("lookup_batch: " + std::to_string(n) + " footprints but room for " + std::to_string(out.size()) +
                " results (expected equal sizes)");
  const Plan& p = *plan_;
  if (n == 0) return;
  if (p.kind == Plan::Kind::Footprints) {
    const simd::FootprintFields f{{fps.u, fps.v, fps.dudx, fps.dvdx, fps.dudy, fps.dvdy}};
    return p.kernels->fields(p.view.p, f, n, reinterpret_cast<float*>(out.data()));
  }
  // The other plans read whole footprints: gathered a chunk at a time.
  constexpr size_t kChunk = 64;
  std::array<Footprint, kChunk> chunk;
  for (size_t first = 0; first < n; first += kChunk) {
    const size_t m = std::min(kChunk, n - first);
    for (size_t i = 0; i < m; ++i) chunk[i] = fps[first + i];
    (*this)(std::span<const Footprint>(chunk.data(), m), out.subspan(first, m));
  }
}

void lookup_batch(const TextureFilter& filter, std::span<const Footprint> fps, std::span<Texel> out,
                  SimdPath path) {
  BatchLookup(filter, path)(fps, out);
}

}  // namespace tt
