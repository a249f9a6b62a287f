#include "texture/batch_lookup.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "texture/aniso_filter.h"
#include "texture/basic_filters.h"
#include "texture/error.h"
#include "texture/simd/kernels.h"

namespace tt {
namespace {

// The kernels read footprints as 6 consecutive doubles and write texels as 4 consecutive floats.
static_assert(sizeof(Footprint) == 6 * sizeof(double) && offsetof(Footprint, dx) == 2 * sizeof(double) &&
              offsetof(Footprint, dy) == 4 * sizeof(double));
static_assert(sizeof(Texel) == 4 * sizeof(float));

struct Kernels {
  void (*footprints)(const simd::PyramidView&, const double*, size_t, float*);
  void (*at_lod)(const simd::PyramidView&, const double*, const double*, const double*, size_t, float*);
};

const Kernels* kernels(SimdPath path) {
#if TT_X86_KERNELS
  static const Kernels avx2{simd::trilinear_footprints_avx2, simd::trilinear_at_lod_avx2};
  static const Kernels avx512{simd::trilinear_footprints_avx512, simd::trilinear_at_lod_avx512};
  if (path == SimdPath::Avx2) return &avx2;
  if (path == SimdPath::Avx512) return &avx512;
#else
  (void)path;
#endif
  return nullptr;
}

bool cpu_reports(SimdPath path) {
#if TT_X86_KERNELS
  switch (path) {
    case SimdPath::Scalar: return true;
    case SimdPath::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdPath::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  }
  return false;
#else
  return path == SimdPath::Scalar;
#endif
}

SimdPath detect() {
  const char* env = std::getenv("TT_SIMD");
  if (env && *env) {
    const auto p = parse_simd_path(env);
    if (!p) throw Error("TT_SIMD='" + std::string(env) + "': expected scalar, avx2 or avx512");
    if (!simd_path_supported(*p))
      throw Error("TT_SIMD='" + std::string(env) + "': this CPU (or this build) has no " + std::string(to_string(*p)) +
                  " kernels; expected one of scalar" + (simd_path_supported(SimdPath::Avx2) ? ", avx2" : ""));
    return *p;
  }
  for (SimdPath p : {SimdPath::Avx512, SimdPath::Avx2})
    if (simd_path_supported(p)) return p;
  return SimdPath::Scalar;
}

// What the kernels read (texture/simd/kernels.h): float32 RGBA, row-major, no padding, < 2^31 texels.
bool kernel_storage(const Image& img) {
  return img.layout == TexelLayout::RowMajor && img.width > 0 && img.height > 0 &&
         img.texels.size() == img.texel_count() && img.texel_count() < (size_t(1) << 31);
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
    if (p.count == 0) p.width = img.width, p.height = img.height;
    if (!kernel_storage(img) || img.width != std::max(1, p.width >> p.count) ||
        img.height != std::max(1, p.height >> p.count))
      return false;
    levels[size_t(p.count++)] = {reinterpret_cast<const float*>(img.texels.data()), img.width, img.height};
    return true;
  }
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

}  // namespace

std::string_view to_string(SimdPath path) {
  switch (path) {
    case SimdPath::Scalar: return "scalar";
    case SimdPath::Avx2: return "avx2";
    case SimdPath::Avx512: return "avx512";
  }
  return "";
}

std::optional<SimdPath> parse_simd_path(std::string_view name) {
  for (SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

bool simd_path_supported(SimdPath path) {
  return (path == SimdPath::Scalar || kernels(path) != nullptr) && cpu_reports(path);
}

SimdPath active_simd_path() {
  static const SimdPath path = detect();
  return path;
}

bool batch_has_kernel(const TextureFilter& filter, SimdPath path) {
  if (path == SimdPath::Scalar || !simd_path_supported(path)) return false;
  const auto view = kernel_view(filter);
  return view && view->ok;
}

void lookup_batch(const TextureFilter& filter, std::span<const Footprint> fps, std::span<Texel> out,
                  SimdPath path) {
  if (out.size() != fps.size())
    throw Error("lookup_batch: " + std::to_string(fps.size()) + " footprints but room for " +
                std::to_string(out.size()) + " results (expected equal sizes)");
  if (!simd_path_supported(path))
    throw Error("lookup_batch: SIMD path '" + std::string(to_string(path)) + "' is not supported by this CPU or build");
  const Kernels* k = kernels(path);
  const auto view = k ? kernel_view(filter) : std::nullopt;
  if (!view || !view->ok || fps.empty()) return scalar_loop(filter, fps, out);
  const simd::PyramidView p = view->pyramid();
  if (const auto* a = dynamic_cast<const AnisoFilter*>(&filter)) return aniso_batch(*a, p, *k, fps, out);
  k->footprints(p, reinterpret_cast<const double*>(fps.data()), fps.size(), reinterpret_cast<float*>(out.data()));
}

}  // namespace tt
