#include "texture/filters/basic_filters.h"

#include <bit>

#include <emmintrin.h>
#if defined(__SSE4_1__)
#include <smmintrin.h>
#endif

#include "texture/core/simd_path.h"
#include "texture/filters/pyramid_kernels.h"
#include "texture/core/lod.h"
#include "texture/filters/sample.h"

namespace tt {

Texel PointFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 1;
  }
  return sample_nearest(tex_->base(), fp.uv, wrap_);
}

MipNearestFilter::MipNearestFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap) {}

Texel MipNearestFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const double lod = lod_from_width(footprint_width_texels(fp, tex_->width(), tex_->height()));
  const int top = pyramid_->levels() - 1;
  int level = 0;
  if (lod >= double(top))
    level = top;
  else if (lod > 0.0)
    level = int(std::floor(lod + 0.5));
  if (stats) {
    stats->lod = lod;
    stats->add_level(level, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(pyramid_->level(level), fp.uv, wrap_);
}

namespace {

#include "texture/filters/simd/fast_read.inc"

// reduce_uv in one SSE2 register (u low); repeat on both axes, the common case, without the switch.
// The reduction itself in packed lanes (a truncation pair, a compare and a range check) was tried and is
// slower than this for both trilinear and aniso (docs/simd.md).
inline __m128d reduce_pair(glm::dvec2 uv, WrapMode w) {
  if (w.u == Wrap::Repeat && w.v == Wrap::Repeat) [[likely]]
    return _mm_set_pd(reduce_coordinate(uv.y, Wrap::Repeat), reduce_coordinate(uv.x, Wrap::Repeat));
  return _mm_set_pd(reduce_coordinate(uv.y, w.v), reduce_coordinate(uv.x, w.u));
}

// A register's texel as lookup returns it, its halves in two xmm registers (simd::TexelBits): a store and
// two reloads otherwise.
inline Texel store(__m128 v) {
  return std::bit_cast<Texel>(
      simd::TexelBits{_mm_cvtsd_f64(_mm_castps_pd(v)), _mm_cvtsd_f64(_mm_castps_pd(_mm_movehl_ps(v, v)))});
}

std::vector<const Image*> levels_of(const MipPyramid& p) {
  std::vector<const Image*> out;
  for (int i = 0; i < p.levels(); ++i) out.push_back(&p.level(i));
  return out;
}

}  // namespace

static_assert(int(Wrap::Repeat) == 0 && int(Wrap::Clamp) == 1 && int(Wrap::Mirror) == 2,
              "simd::FastRead's wrap codes are tt::Wrap's values");
static_assert(sizeof(Footprint) == 6 * sizeof(double), "the AVX2 read takes a footprint as 6 doubles");

FastLevels::FastLevels(const std::vector<const Image*>& images, WrapMode wrap) : wrap_(wrap) {
  if (wrap.u == Wrap::Black || wrap.v == Wrap::Black) return;  // outside reads no texel: the general path
  for (const Image* img : images) {
    const bool fits = img->format == TexelFormat::Float32 && img->width < kMaxSide && img->height < kMaxSide;
    std::optional<LevelParts> p = fits ? level_parts(*img, wrap) : std::nullopt;
    if (!p) {
      parts_.clear();
      return;
    }
    parts_.push_back(std::move(*p));
  }
  for (size_t i = 0; i < images.size(); ++i)
    levels_.push_back({&images[i]->texels.data()->x, double(images[i]->width), double(images[i]->height),
                       parts_[i].row0(), parts_[i].col0()});
#if TT_X86_KERNELS
  wide_ = !levels_.empty() && active_simd_path() != SimdPath::Scalar;
#endif
}

simd::FastRead FastLevels::read(int width, int height) const {
  return {levels_.data(), int32_t(levels_.size()), width, height, int32_t(wrap_.u), int32_t(wrap_.v)};
}

BilinearFilter::BilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      wrap_(opt.wrap),
      fast_({&tex_->base()}, wrap_),
      read_(fast_.read(tex_->width(), tex_->height())) {}

// The AVX2 read alone in lookup, the rest out of line: one function for both would make the compiler save
// three registers and set up a frame on every call, the fast one included (docs/simd.md).
Texel BilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
#if TT_X86_KERNELS
  if (fast_.wide() && !stats && !detail::active_counter) [[likely]]
    return std::bit_cast<Texel>(simd::bilinear_read_avx2(read_, &fp.uv.x));
#endif
  return lookup_baseline(fp, stats);
}

[[gnu::noinline]] Texel BilinearFilter::lookup_baseline(const Footprint& fp, LookupStats* stats) const {
  if (!fast_.empty() && !stats && !detail::active_counter) [[likely]]
    return store(bilinear_fast(fast_[0], reduce_pair(fp.uv, wrap_)));
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(tex_->base(), fp.uv, wrap_);
}

TrilinearFilter::TrilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap),
      fast_(levels_of(*pyramid_), wrap_),
      read_(fast_.read(tex_->width(), tex_->height())),
      levels_(pyramid_->levels()) {}

// at_lod's body, inlined into lookup as well: no call, argument moves or spill of the blend.
[[gnu::always_inline]] inline Texel TrilinearFilter::at_lod_inline(glm::dvec2 uv, double lod,
                                                                   LookupStats* stats) const {
  // The counting mode needs every read through note_read, and statistics the general path's bookkeeping.
#if TT_X86_KERNELS
  if (fast_.wide() && !stats && !detail::active_counter) [[likely]]
    return std::bit_cast<Texel>(simd::trilinear_at_lod_read_avx2(read_, &uv.x, lod));
#endif
  const LevelBlend b = blend_levels(lod, levels_);
  if (!fast_.empty() && !stats && !detail::active_counter) [[likely]] {
    const __m128d reduced = reduce_pair(uv, wrap_);
    __m128 v = bilinear_fast(fast_[size_t(b.fine)], reduced);
    if (b.t != 0.0) v = lerp(v, bilinear_fast(fast_[size_t(b.coarse)], reduced), _mm_set1_ps(float(b.t)));
    return store(v);
  }
  return at_levels(b, reduce_uv(uv, wrap_), stats);
}

// uv + s axis component by component, scalar: GCC's SLP vectoriser pairs the halves through the stack
// (two 8-byte stores, then a 16-byte load, which no store forwards: a stall a probe; docs/simd.md).
// Clang does not pair them.
#if defined(__GNUC__) && !defined(__clang__)
[[gnu::optimize("no-tree-slp-vectorize")]]
#endif
glm::dvec2
probe_point(glm::dvec2 uv, glm::dvec2 axis, int k, int n) {
  const double s = (k + 0.5) / n - 0.5;
  return {uv.x + s * axis.x, uv.y + s * axis.y};
}

glm::dvec4 TrilinearFilter::sum_along(glm::dvec2 uv, glm::dvec2 axis, int n, double lod) const {
#if TT_X86_KERNELS
  if (fast_.wide() && !detail::active_counter) [[likely]] {
    glm::dvec4 sum;
    simd::trilinear_sum_along_avx2(read_, &uv.x, &axis.x, n, lod, &sum.x);
    return sum;
  }
#endif
  const LevelBlend b = blend_levels(lod, levels_);
  if (!fast_.empty() && !detail::active_counter) [[likely]] {
    const FastLevels::Level &fine = fast_[size_t(b.fine)], &coarse = fast_[size_t(b.coarse)];
    const __m128 t = _mm_set1_ps(float(b.t));
    // glm's dvec4 += dvec4(Texel), two lanes at a time: each float widened exactly, each sum one rounding.
    __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();
    for (int k = 0; k < n; ++k) {
      const __m128d reduced = reduce_pair(probe_point(uv, axis, k, n), wrap_);
      __m128 v = bilinear_fast(fine, reduced);
      if (b.t != 0.0) v = lerp(v, bilinear_fast(coarse, reduced), t);
      lo = _mm_add_pd(lo, _mm_cvtps_pd(v));
      hi = _mm_add_pd(hi, _mm_cvtps_pd(_mm_movehl_ps(v, v)));
    }
    glm::dvec4 sum;
    _mm_storeu_pd(&sum.x, lo);
    _mm_storeu_pd(&sum.z, hi);
    return sum;
  }
  glm::dvec4 sum(0.0);
  for (int k = 0; k < n; ++k) sum += glm::dvec4(at_levels(b, reduce_uv(probe_point(uv, axis, k, n), wrap_), nullptr));
  return sum;
}

Texel TrilinearFilter::at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const {
  return at_lod_inline(uv, lod, stats);
}

// Out of line, so the fast path above keeps its registers to itself.
[[gnu::noinline]] Texel TrilinearFilter::at_levels(const LevelBlend& b, glm::dvec2 reduced, LookupStats* stats) const {
  Texel fine = sample_bilinear_reduced(pyramid_->level(b.fine), reduced, wrap_);
  if (b.t == 0.0) {
    if (stats) {
      stats->add_level(b.fine, 1.0);
      stats->texels += 4;
    }
    return fine;
  }
  Texel coarse = sample_bilinear_reduced(pyramid_->level(b.coarse), reduced, wrap_);
  if (stats) {
    stats->add_level(b.fine, 1.0 - b.t);
    stats->add_level(b.coarse, b.t);
    stats->texels += 8;
  }
  return fine + (coarse - fine) * float(b.t);
}

Texel TrilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
#if TT_X86_KERNELS
  if (fast_.wide() && !stats && !detail::active_counter) [[likely]]
    return std::bit_cast<Texel>(simd::trilinear_read_avx2(read_, &fp.uv.x));
#endif
  return lookup_baseline(fp, stats);
}

[[gnu::noinline]] Texel TrilinearFilter::lookup_baseline(const Footprint& fp, LookupStats* stats) const {
  const double lod = footprint_lod(fp, tex_->width(), tex_->height());
  if (stats) stats->lod = lod;
  return at_lod_inline(fp.uv, lod, stats);
}

std::unique_ptr<const BatchPlan> BilinearFilter::batch_plan(SimdPath path) const {
  return footprint_kernel_plan(LevelsView(image(), wrap()), path);
}

std::unique_ptr<const BatchPlan> TrilinearFilter::batch_plan(SimdPath path) const {
  return footprint_kernel_plan(LevelsView(pyramid(), wrap()), path);
}

}  // namespace tt
