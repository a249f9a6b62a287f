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

// Bilinear at reduced uv on a float32 level of layout L under repeat wrap: sample_bilinear_reduced's
// operations in its order (the same bits; tests/texture/texel_layout_test.cpp compares the two layouts and
// texel_format_test float32 with the general path of the other formats), without the branches other
// storages and wrap modes need. uv in [0, 1] puts x0 in [-1, W - 1], so each axis wraps by one compare.

template <TexelLayout L>
inline __m128 bilinear_float32_repeat(const Image& img, glm::dvec2 reduced) {
  // reduced in [0, 1], so x in [-0.5, W - 0.5], and x = -0 would need reduced.x * W = -0.5.
  const double x = reduced.x * img.width - 0.5, y = reduced.y * img.height - 0.5;
  const int64_t x0 = floor_to_index(x), y0 = floor_to_index(y);
  const double fx = double(x0), fy = double(y0);
  const float tx = float(x - fx), ty = float(y - fy);
  const int64_t w = img.width, h = img.height;
  const int64_t xa = x0 < 0 ? w - 1 : x0, xb = x0 + 1 == w ? 0 : x0 + 1;
  const int64_t ya = y0 < 0 ? h - 1 : y0, yb = y0 + 1 == h ? 0 : y0 + 1;
  const auto row = [&](int64_t y) { return L == TexelLayout::RowMajor ? size_t(y) * size_t(w) : tiled_row_part(y, img.tiles_x); };
  const auto col = [&](int64_t x) { return L == TexelLayout::RowMajor ? size_t(x) : tiled_col_part(x); };
  const Texel* row_a = img.texels.data() + row(ya);
  const Texel* row_b = img.texels.data() + row(yb);
  const size_t ca = col(xa), cb = col(xb);
  const __m128 vx = _mm_set1_ps(tx);
  const __m128 top = lerp(load(row_a[ca]), load(row_a[cb]), vx), bottom = lerp(load(row_b[ca]), load(row_b[cb]), vx);
  return lerp(top, bottom, _mm_set1_ps(ty));
}

// The layout of the fast path, or none: every level float32 in one layout, repeat on both axes.
std::optional<TexelLayout> fast_path_layout(const MipPyramid& p, WrapMode wrap) {
  if (wrap.u != Wrap::Repeat || wrap.v != Wrap::Repeat) return std::nullopt;
  const TexelLayout layout = p.level(0).layout;
  for (int i = 0; i < p.levels(); ++i) {
    const Image& img = p.level(i);
    if (img.format != TexelFormat::Float32 || img.layout != layout) return std::nullopt;
  }
  return layout;
}

template <TexelLayout L>
Texel trilinear_float32_repeat(const MipPyramid& p, const LevelBlend& b, glm::dvec2 reduced) {
  __m128 v = bilinear_float32_repeat<L>(p.level(b.fine), reduced);
  if (b.t != 0.0) v = lerp(v, bilinear_float32_repeat<L>(p.level(b.coarse), reduced), _mm_set1_ps(float(b.t)));
  Texel out;
  _mm_storeu_ps(&out.x, v);
  return out;
}

}  // namespace

TrilinearFilter::TrilinearFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)), pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap), fast_layout_(fast_path_layout(*pyramid_, wrap_)), levels_(pyramid_->levels()) {}

Texel TrilinearFilter::at_lod(glm::dvec2 uv, double lod, LookupStats* stats) const {
  const LevelBlend b = blend_levels(lod, levels_);
  // The counting mode needs every read through note_read, and statistics the general path's bookkeeping.
  if (fast_layout_ && !stats && !detail::active_counter) [[likely]] {
    // reduce_uv's repeat branch on both axes (the fast path's wrap), without the switch.
    const glm::dvec2 reduced{reduce_coordinate(uv.x, Wrap::Repeat), reduce_coordinate(uv.y, Wrap::Repeat)};
    return *fast_layout_ == TexelLayout::RowMajor ? trilinear_float32_repeat<TexelLayout::RowMajor>(*pyramid_, b, reduced)
                                                  : trilinear_float32_repeat<TexelLayout::Tiled>(*pyramid_, b, reduced);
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
