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

Texel BilinearFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  if (stats) {
    stats->add_level(0, 1.0);
    stats->texels += 4;
  }
  return sample_bilinear(tex_->base(), fp.uv, wrap_);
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

// floor(x) for x in [-1, 2^62]: truncation and one compare (std::floor is a long sequence in the baseline
// x86-64 build, which has no SSE4.1 rounding instruction). The same value: x here is never -0 (see below).
inline int64_t floor_to_index(double x) {
  const auto t = int64_t(x);  // towards zero
  return t - int64_t(double(t) > x);
}

// Bilinear at reduced uv on a fast level: sample_bilinear_reduced's operations in its order (the same bits;
// tests/texture/texel_layout_test.cpp compares the two layouts and texel_format_test float32 with the
// general path of the other formats), without the branches other storages and wrap modes need. The
// level's tables (texture/level_parts.h) give both rows and both columns, wrapped, in either layout.
template <class Level>
inline __m128 bilinear_fast(const Level& l, glm::dvec2 reduced) {
  // reduced in [0, 1], so x in [-0.5, W - 0.5], and x = -0 would need reduced.x * W = -0.5.
  const double x = reduced.x * l.width - 0.5, y = reduced.y * l.height - 0.5;
  const int64_t x0 = floor_to_index(x), y0 = floor_to_index(y);
  const double fx = double(x0), fy = double(y0);
  const float tx = float(x - fx), ty = float(y - fy);
  const Texel* row_a = l.texels + l.rows[y0 + 1];
  const Texel* row_b = l.texels + l.rows[y0 + 2];
  const uint32_t ca = l.cols[x0 + 1], cb = l.cols[x0 + 2];
  const __m128 vx = _mm_set1_ps(tx);
  const __m128 top = lerp(load(row_a[ca]), load(row_a[cb]), vx), bottom = lerp(load(row_b[ca]), load(row_b[cb]), vx);
  return lerp(top, bottom, _mm_set1_ps(ty));
}

}  // namespace

TrilinearFilter::TrilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap), levels_(pyramid_->levels()) {
  // The fast path: every level float32, repeat on both axes, every level's parts in 32 bits.
  if (wrap_.u != Wrap::Repeat || wrap_.v != Wrap::Repeat) return;
  for (int i = 0; i < levels_; ++i) {
    const Image& img = pyramid_->level(i);
    std::optional<RepeatParts> p = img.format == TexelFormat::Float32 ? repeat_parts(img) : std::nullopt;
    if (!p) {
      parts_.clear();
      return;
    }
    parts_.push_back(std::move(*p));
  }
  for (int i = 0; i < levels_; ++i) {
    const Image& img = pyramid_->level(i);
    fast_.push_back({img.texels.data(), double(img.width), double(img.height), parts_[size_t(i)].rows.data(),
                     parts_[size_t(i)].cols.data()});
  }
}

Texel TrilinearFilter::at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const {
  const LevelBlend b = blend_levels(lod, levels_);
  // The counting mode needs every read through note_read, and statistics the general path's bookkeeping.
  if (!fast_.empty() && !stats && !detail::active_counter) [[likely]] {
    // reduce_uv's repeat branch on both axes (the fast path's wrap), without the switch.
    const glm::dvec2 reduced{reduce_coordinate(uv.x, Wrap::Repeat), reduce_coordinate(uv.y, Wrap::Repeat)};
    __m128 v = bilinear_fast(fast_[size_t(b.fine)], reduced);
    if (b.t != 0.0) v = lerp(v, bilinear_fast(fast_[size_t(b.coarse)], reduced), _mm_set1_ps(float(b.t)));
    Texel out;
    _mm_storeu_ps(&out.x, v);
    return out;
  }
  return at_levels(b, reduce_uv(uv, wrap_), stats);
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
  const double lod = footprint_lod(fp, tex_->width(), tex_->height());
  if (stats) stats->lod = lod;
  return at_lod(fp.uv, lod, stats);
}

}  // namespace tt
