#include "texture/basic_filters.h"

#include <xmmintrin.h>

#include "texture/lod.h"
#include "texture/sample.h"

namespace tt {

Texel PointFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 1;
  }
  return sample_nearest(tex_->base(), fp.uv, wrap_);
}

MipNearestFilter::MipNearestFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)), wrap_(opt.wrap) {}

Texel MipNearestFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const double lod = lod_from_width(footprint_width_texels(fp, tex_->width(), tex_->height()));
  const int top = pyramid_->levels() - 1;
  int level = 0;
  if (lod >= double(top)) level = top;
  else if (lod > 0.0) level = int(std::floor(lod + 0.5));
  if (stats) {
    stats->lod = lod;
    stats->add_level(level, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(pyramid_->level(level), fp.uv, wrap_);
}

namespace {

// A texel's four channels in one SSE register (baseline x86-64). glm's vec4 arithmetic compiles to four
// scalar operations a line here; the packed ones round each lane exactly as those do (IEEE single, no
// fused multiply-add in the baseline instruction set), so the results are the same bits.
inline __m128 load(const Texel& t) { return _mm_loadu_ps(&t.x); }
inline __m128 lerp(__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t)); }

// reduce_uv in one SSE2 register (u low); repeat on both axes, the common case, without the switch.
// Tried: the reduction itself in packed lanes (a truncation pair, a compare and a range check); the
// trilinear lookup got slower (33.4 -> 38.7 us per 1024 on the plane set), the aniso one faster (185 ->
// 177), against 29.5 and 171 for this.
inline __m128d reduce_pair(glm::dvec2 uv, WrapMode w) {
  if (w.u == Wrap::Repeat && w.v == Wrap::Repeat) [[likely]]
    return _mm_set_pd(reduce_coordinate(uv.y, Wrap::Repeat), reduce_coordinate(uv.x, Wrap::Repeat));
  return _mm_set_pd(reduce_coordinate(uv.y, w.v), reduce_coordinate(uv.x, w.u));
}

// Bilinear at reduced (u, v) on a fast level: sample_bilinear_reduced's operations in its order, both axes
// at once in SSE2 lanes (the same bits: tests/texture/trilinear_test.cpp compares this path with the
// general one, tests/texture/texel_layout_test.cpp the two layouts), without the branches other storages
// and wrap modes need. The level's tables (texture/level_parts.h) give both rows and both columns,
// wrapped, in either layout.
inline __m128 bilinear_fast(const FastLevels::Level& l, __m128d reduced) {
  // reduced in [0, 1] (repeat), [0, 2] (mirror; or a tiny negative u that gives x = -0.5 all the same) or
  // [-1, 2] (clamp), so x in [-W - 0.5, 2W - 0.5] and x0 and x0 + 1 in the tables' range; W < 2^30
  // (FastLevels::kMaxSide), so int32 lanes hold the floor and x0 + 1.
  const __m128d xy = _mm_sub_pd(_mm_mul_pd(reduced, _mm_loadu_pd(&l.width)), _mm_set1_pd(0.5));
  const __m128i t = _mm_cvttpd_epi32(xy);  // towards zero
  const __m128d below = _mm_cmpgt_pd(_mm_cvtepi32_pd(t), xy);
  // floor: t - 1 where t > x (the mask's low words are -1 there)
  const __m128i i0 = _mm_add_epi32(t, _mm_shuffle_epi32(_mm_castpd_si128(below), _MM_SHUFFLE(3, 3, 2, 0)));
  const __m128 f = _mm_cvtpd_ps(_mm_sub_pd(xy, _mm_cvtepi32_pd(i0)));  // (tx, ty, 0, 0)
  const int x0 = _mm_cvtsi128_si32(i0), y0 = _mm_cvtsi128_si32(_mm_srli_si128(i0, 4));
  const Texel* row_a = l.texels + l.rows[y0];
  const Texel* row_b = l.texels + l.rows[y0 + 1];
  const uint32_t ca = l.cols[x0], cb = l.cols[x0 + 1];
  const __m128 vx = _mm_shuffle_ps(f, f, 0x00);
  const __m128 top = lerp(load(row_a[ca]), load(row_a[cb]), vx), bottom = lerp(load(row_b[ca]), load(row_b[cb]), vx);
  return lerp(top, bottom, _mm_shuffle_ps(f, f, 0x55));
}

inline Texel store(__m128 v) {
  Texel out;
  _mm_storeu_ps(&out.x, v);
  return out;
}

std::vector<const Image*> levels_of(const MipPyramid& p) {
  std::vector<const Image*> out;
  for (int i = 0; i < p.levels(); ++i) out.push_back(&p.level(i));
  return out;
}

}  // namespace

FastLevels::FastLevels(const std::vector<const Image*>& images, WrapMode wrap) {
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
    levels_.push_back({images[i]->texels.data(), double(images[i]->width), double(images[i]->height),
                       parts_[i].row0(), parts_[i].col0()});
}

BilinearFilter::BilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), wrap_(opt.wrap), fast_({&tex_->base()}, wrap_) {}

Texel BilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (!fast_.empty() && !stats && !detail::active_counter) [[likely]]
    return store(bilinear_fast(fast_[0], reduce_pair(fp.uv, wrap_)));
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(tex_->base(), fp.uv, wrap_);
}

TrilinearFilter::TrilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap), fast_(levels_of(*pyramid_), wrap_), levels_(pyramid_->levels()) {}

// at_lod's body, inlined into lookup as well: no call, argument moves or spill of the blend (trilinear
// plane 29.5 -> 29.2 us per 1024).
[[gnu::always_inline]] inline Texel TrilinearFilter::at_lod_inline(glm::dvec2 uv, double lod, LookupStats* stats) const {
  const LevelBlend b = blend_levels(lod, levels_);
  // The counting mode needs every read through note_read, and statistics the general path's bookkeeping.
  if (!fast_.empty() && !stats && !detail::active_counter) [[likely]] {
    const __m128d reduced = reduce_pair(uv, wrap_);
    __m128 v = bilinear_fast(fast_[size_t(b.fine)], reduced);
    if (b.t != 0.0) v = lerp(v, bilinear_fast(fast_[size_t(b.coarse)], reduced), _mm_set1_ps(float(b.t)));
    return store(v);
  }
  return at_levels(b, reduce_uv(uv, wrap_), stats);
}

glm::dvec2 probe_point(glm::dvec2 uv, glm::dvec2 axis, int k, int n) { return uv + ((k + 0.5) / n - 0.5) * axis; }

glm::dvec4 TrilinearFilter::sum_along(glm::dvec2 uv, glm::dvec2 axis, int n, double lod) const {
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

Texel TrilinearFilter::at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const { return at_lod_inline(uv, lod, stats); }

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
  const double lod = footprint_lod(fp, tex_->width(), tex_->height());
  if (stats) stats->lod = lod;
  return at_lod_inline(fp.uv, lod, stats);
}

}  // namespace tt
