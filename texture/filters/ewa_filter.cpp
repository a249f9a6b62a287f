#include "texture/filters/ewa_filter.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "texture/core/simd_path.h"
#include "texture/core/footprint_axes.h"
#include "texture/core/lod.h"
#include "texture/filters/sample.h"

namespace tt {

EwaFilter::EwaFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format)),
      wrap_(opt.wrap),
      max_aniso_(std::max(1, opt.max_aniso)),
      alpha_(opt.ewa_alpha > 0.0 ? opt.ewa_alpha : 2.0),
      radius2_(opt.ewa_radius > 0.0 ? opt.ewa_radius * opt.ewa_radius : 1.0),
      max_texels_(std::max(16, opt.ewa_max_texels)),
      exp2_scale_(float(-alpha_ * 1.4426950408889634)),  // log2(e)
      edge_(ewa_block_edge(exp2_scale_)),                // weights fall to 0 at r = 1: no pop as a texel enters
      block_kernel_(ewa_block_kernel(active_simd_path())),
      lines_kernel_(ewa_lines_kernel(active_simd_path())) {
  for (int k = 0; k < pyramid_->levels(); ++k) {
    const Image& img = pyramid_->level(k);
    level_scale_.emplace_back(double(img.width) / tex_->width(), double(img.height) / tex_->height());
    // Float32 lines are read in place: row-major ones inside the level by stride, every other one (tiled,
    // or wrapping round the level) through the level's parts under the filter's wrap modes.
    parts_.push_back(img.format == TexelFormat::Float32 ? level_parts(img, wrap_) : std::nullopt);
  }
}

namespace {

// floor and ceil to an integer for finite |x| < 2^63 (texel coordinates here), the same values as
// int64_t(std::floor(x)) and int64_t(std::ceil(x)): without SSE4.1 (the baseline build) those are calls
// into libm, two a scan line and two a level.
inline int64_t floor_to_int(double x) {
  const auto i = int64_t(x);  // truncates towards zero
  return x < double(i) ? i - 1 : i;
}
inline int64_t ceil_to_int(double x) {
  const auto i = int64_t(x);
  return x > double(i) ? i + 1 : i;
}

// The level's quadratic form E = S e0 S + (alpha / 2) I, with S = diag(sx, sy).
struct LevelForm {
  double xx, xy, yy;
};

LevelForm level_form(const double e0[3], double sx, double sy, double alpha) {
  return {e0[0] * sx * sx + 0.5 * alpha, e0[1] * sx * sy, e0[2] * sy * sy + 0.5 * alpha};
}

}  // namespace

EwaFilter::Scan EwaFilter::scan(int level, glm::dvec2 uv, glm::dvec2 reduced, const double e0[3]) const {
  const Image& img = pyramid_->level(level);
  const LevelForm e = level_form(e0, level_scale_[size_t(level)].x, level_scale_[size_t(level)].y, alpha_);
  // Inverse of E: the coefficients of r^2 = A x^2 + 2 B x y + C y^2. det >= (alpha/2)^2 > 0.
  const double det = e.xx * e.yy - e.xy * e.xy;
  const double inv_det = 1.0 / det;
  const double A = e.yy * inv_det, B = -e.xy * inv_det, C = e.xx * inv_det;
  const double cx = reduced.x * img.width - 0.5;  // centre in texel-index units
  const double cy = reduced.y * img.height - 0.5;
  // Scan lines run along the ellipse's wider extent, so that a tall thin ellipse (the receding plane's)
  // costs a few long lines rather than many lines of one or two texels, each with its own square root.
  // The "outer" axis indexes the lines, the "inner" one runs along them.
  Scan s;  // every member set below
  s.img = &img;
  s.uv = uv;
  s.by_columns = e.yy > e.xx;
  s.parts = parts_[size_t(level)] ? &*parts_[size_t(level)] : nullptr;
  s.a = s.by_columns ? C : A;
  s.B = B;
  s.c = s.by_columns ? A : C;
  s.ci = s.by_columns ? cy : cx;
  s.co = s.by_columns ? cx : cy;
  s.n_inner = s.by_columns ? img.height : img.width;
  s.n_outer = s.by_columns ? img.width : img.height;
  s.wrap_inner = s.by_columns ? wrap_.v : wrap_.u;
  s.wrap_outer = s.by_columns ? wrap_.u : wrap_.v;
  const double half_outer = std::sqrt(s.by_columns ? e.xx : e.yy);
  const double half_inner = std::sqrt(s.by_columns ? e.yy : e.xx);
  s.box_texels = (2.0 * half_inner + 1.0) * (2.0 * half_outer + 1.0);
  if (!(s.box_texels <= max_texels_)) {  // over the cap (lookup reads a coarser level): no bounds, whose
    s.o0 = s.i0 = 0;                     // texel indices may not even fit an int64
    s.o1 = s.i1 = -1;
    return s;
  }
  s.o0 = ceil_to_int(s.co - half_outer);
  s.o1 = floor_to_int(s.co + half_outer);
  s.i0 = ceil_to_int(s.ci - half_inner);
  s.i1 = floor_to_int(s.ci + half_inner);
  return s;
}

void EwaFilter::prefetch(const Scan& s) const {
  // Scattered lookups wait on memory: asking for each line's middle before any weight is computed puts the
  // misses of every line (of both levels) in flight together, instead of each line's after the previous
  // line's sums. Two texels either side of the centre: the lines of 16-byte texels hold four.
  const Image& img = *s.img;
  if (is_block(s)) {
    // A box inside the level: every 64-byte line it covers, row by row (rows are what memory holds
    // together; a column scan's lines are columns, each texel of them in a row-major line of its own).
    // Row-major lines hold 64 / texel_bytes texels of a row; tiled ones at least 2 x 2.
    const bool tiled = img.layout == TexelLayout::Tiled;
    const int64_t x0 = s.by_columns ? s.o0 : s.i0, x1 = s.by_columns ? s.o1 : s.i1;
    const int64_t y0 = s.by_columns ? s.i0 : s.o0, y1 = s.by_columns ? s.i1 : s.o1;
    const int64_t step_x = tiled ? 2 : int64_t(64 / img.texel_bytes()), step_y = tiled ? 2 : 1;
    for (int64_t y = y0; y <= y1 + step_y - 1; y += step_y) {
      const size_t row = img.row_part(std::min(y, y1));
      for (int64_t x = x0; x < x1; x += step_x) __builtin_prefetch(img.address(row + img.col_part(x)));
      __builtin_prefetch(img.address(row + img.col_part(x1)));
    }
    return;
  }
  const int64_t mid = int64_t(s.ci);
  for (int64_t o = s.o0; o <= s.o1; ++o) {
    const int64_t oi = wrap_index(o, s.n_outer, s.wrap_outer);
    if (oi < 0) continue;
    for (int64_t i : {mid - 2, mid + 2}) {
      const int64_t ii = wrap_index(i, s.n_inner, s.wrap_inner);
      if (ii >= 0) __builtin_prefetch(img.address(s.outer_part(oi) + s.inner_part(ii)));
    }
  }
}

void EwaFilter::block_sum(const Scan& s, simd::EwaBlockSum& r) const {
  const Image& img = *s.img;
  const bool by_columns = s.by_columns;
  const int n_inner = int(s.i1 - s.i0 + 1), n_outer = int(s.o1 - s.o0 + 1);
  simd::EwaBlockView v;
  v.n_inner = n_inner;
  v.n_outer = n_outer;
  v.a = float(s.a);
  v.b = float(2.0 * s.B);
  v.c = float(s.c);
  v.d0 = float(double(s.i0) - s.ci);
  v.e0 = float(double(s.o0) - s.co);
  v.exp2_scale = exp2_scale_;
  v.edge = edge_;
  alignas(32) float box[simd::kEwaBlockMax * simd::kEwaBlockMax * 4];
  if (s.parts && img.layout == TexelLayout::Tiled) {  // tiled float32, in place through the level's parts
    v.texels = &img.texels[0].x;
    v.inner_offsets = s.inner_parts() + s.i0;
    v.outer_offsets = s.outer_parts() + s.o0;
  } else if (img.format == TexelFormat::Float32 && img.layout == TexelLayout::RowMajor) {  // read in place
    const ptrdiff_t row = 4 * ptrdiff_t(img.width);
    v.texels = &img.texels[s.outer_part(s.o0) + s.inner_part(s.i0)].x;
    v.inner_stride = by_columns ? row : 4;
    v.outer_stride = by_columns ? 4 : row;
  } else {  // copied (and decoded) into the box first: the same values, so the same sums
    for (int o = 0; o < n_outer; ++o) {
      const size_t line = s.outer_part(s.o0 + o);
      for (int k = 0; k < n_inner; ++k) {
        const Texel t = img.texel(line + s.inner_part(s.i0 + k));
        std::memcpy(box + (o * simd::kEwaBlockMax + k) * 4, &t, sizeof t);
      }
    }
    v.texels = box;
    v.inner_stride = 4;
    v.outer_stride = 4 * simd::kEwaBlockMax;
  }
  block_kernel_(v, r);
  if (detail::active_counter == nullptr) [[likely]]
    return;
  for (int o = 0; o < n_outer; ++o)  // counting mode: the texels inside the ellipse, as the line scan notes them
    for (int k = 0; k < n_inner; ++k)
      if (r.inside[o] >> k & 1)
        note_read(img.address(s.outer_part(s.o0 + o) + s.inner_part(s.i0 + k)), img.texel_bytes());
}

bool EwaFilter::is_block(const Scan& s) {
  return s.o0 >= 0 && s.o1 < s.n_outer && s.i0 >= 0 && s.i1 < s.n_inner && s.i1 - s.i0 < kBlockSide &&
         s.o1 - s.o0 < simd::kEwaBlockMax;
}

namespace {

// A lookup's line scan: the lines for the kernel, the texels copied for lines that cannot be read in
// place, and each line's place in the level (for counting mode). Reused by every lookup on the thread.
struct LineScratch {
  std::vector<simd::EwaLine> lines;
  std::vector<int64_t> outer, first;  // counting mode, per line: its wrapped outer index and first inner index
  std::vector<float> copies;
  std::vector<std::pair<size_t, size_t>> copy_at;  // (line, first float in copies) of the copied lines
  std::vector<uint8_t> inside;
};

}  // namespace

void EwaFilter::line_sum(const Scan& s, simd::EwaBlockSum& r) const {
  const Image& img = *s.img;
  const double a = s.a, B = s.B, c = s.c, ci = s.ci, co = s.co, inv_a = 1.0 / a;
  // In place: float32 lines, row-major ones inside the level by stride, the others (tiled, or wrapping
  // round the level) through the level's parts (texture/prefilter/level_parts.h). Copied, decoded, first: black
  // lines, lines leaving a black axis or longer than the parts reach, and packed levels. The kernel then
  // sums the same values in the same order whatever the storage.
  const bool in_place = img.format == TexelFormat::Float32 && img.layout == TexelLayout::RowMajor;
  const uint32_t* inner0 = s.parts ? s.inner_parts() : nullptr;
  const bool inner_black = s.wrap_inner == Wrap::Black;
  const ptrdiff_t in_place_stride = s.by_columns ? 4 * ptrdiff_t(img.width) : 4;
  const bool counting = detail::active_counter != nullptr;
  thread_local LineScratch x;
  x.lines.clear();
  x.outer.clear();
  x.first.clear();
  x.copies.clear();
  x.copy_at.clear();
  for (int64_t o = s.o0; o <= s.o1; ++o) {
    const double d_o = double(o) - co;
    // The line's span: a di^2 + 2 B d_o di + c d_o^2 <= 1, a quadratic in di.
    const double disc = B * B * d_o * d_o - a * (c * d_o * d_o - 1.0);
    if (disc < 0.0) continue;
    const double root = std::sqrt(disc);
    const int64_t i0 = ceil_to_int(ci + (-B * d_o - root) * inv_a);
    const int64_t i1 = floor_to_int(ci + (-B * d_o + root) * inv_a);
    if (i1 < i0) continue;
    const int64_t oi = wrap_index(o, s.n_outer, s.wrap_outer);  // -1: a black line (its weights still count)
    const bool inside = i0 >= 0 && i1 < s.n_inner;              // no wrapping along this line
    simd::EwaLine line;
    line.count = int32_t(i1 - i0 + 1);
    line.d0 = float(double(i0) - ci);
    line.e = float(d_o);
    if (in_place && oi >= 0 && inside) {
      line.texels = &img.texels[s.outer_part(oi) + s.inner_part(i0)].x;
      line.stride = in_place_stride;
    } else if (inner0 && oi >= 0 && (inside || (!inner_black && parts_cover(i0, i1, s.n_inner)))) {
      line.texels = &img.texels[s.outer_part(oi)].x;  // the line's base, its positions' parts from the table
      line.stride = 4;
      line.offsets = inner0 + i0;
    } else {
      const size_t at = x.copies.size();
      x.copies.resize(at + 4 * size_t(line.count), 0.0f);  // black texels stay 0
      if (oi >= 0) {
        const size_t part = s.outer_part(oi);
        for (int64_t i = i0; i <= i1; ++i) {
          const int64_t ii = inside ? i : wrap_index(i, s.n_inner, s.wrap_inner);
          if (ii < 0) continue;
          const Texel t = img.texel(part + s.inner_part(ii));
          std::memcpy(&x.copies[at + 4 * size_t(i - i0)], &t, sizeof t);
        }
      }
      line.texels = nullptr;  // set below, once the copies stop growing
      line.stride = 4;
      x.copy_at.push_back({x.lines.size(), at});
    }
    x.lines.push_back(line);
    if (counting) {
      x.outer.push_back(oi);
      x.first.push_back(i0);
    }
  }
  for (const auto& [l, at] : x.copy_at) x.lines[l].texels = x.copies.data() + at;
  simd::EwaLinesView v;
  v.lines = x.lines.data();
  v.n_lines = int32_t(x.lines.size());
  v.a = float(a);
  v.b = float(2.0 * B);
  v.c = float(c);
  v.exp2_scale = exp2_scale_;
  v.edge = edge_;
  v.inside = nullptr;
  if (counting) {
    size_t bytes = 0;
    for (const simd::EwaLine& line : x.lines) bytes += size_t(line.count + 7) / 8;
    x.inside.assign(bytes, 0);
    v.inside = x.inside.data();
  }
  lines_kernel_(v, r);
  if (!counting) [[likely]]
    return;
  // Counting mode: the texels the sums used, as the line scan always noted them (black ones are not read).
  const uint8_t* bits = x.inside.data();
  for (size_t l = 0; l < x.lines.size(); ++l) {
    const int64_t oi = x.outer[l], i0 = x.first[l];
    for (int j = 0; j < x.lines[l].count; j += 8, ++bits)
      for (int k = 0; k < 8 && j + k < x.lines[l].count; ++k) {
        if (!(*bits >> k & 1) || oi < 0) continue;
        const int64_t i = i0 + j + k;
        const int64_t ii = i >= 0 && i < s.n_inner ? i : wrap_index(i, s.n_inner, s.wrap_inner);
        if (ii >= 0) note_read(img.address(s.outer_part(oi) + s.inner_part(ii)), img.texel_bytes());
      }
  }
}

Texel EwaFilter::average(const Scan& s, long long* texels) const {
  glm::vec4 sum(0.0f);
  float wsum = 0.0f;
  long long read = 0;
  // A small ellipse away from the edges: the texels of its bounding box in one vector pass (see the
  // header). Chosen by geometry alone, so every layout, storage and counting mode sums the same texels in
  // the same order.
  if (is_block(s)) {
    simd::EwaBlockSum r;
    block_sum(s, r);
    sum = glm::vec4(r.sum[0], r.sum[1], r.sum[2], r.sum[3]);
    wsum = r.wsum;
    read = r.count;
  } else {
    simd::EwaBlockSum r;
    line_sum(s, r);
    sum = glm::vec4(r.sum[0], r.sum[1], r.sum[2], r.sum[3]);
    wsum = r.wsum;
    read = r.count;
  }
  if (texels) *texels += read;
  if (!(wsum > 0.0)) {
    if (texels) *texels += 4;
    return sample_bilinear(*s.img, s.uv, wrap_);
  }
  return sum / wsum;
}

Texel EwaFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const int top = pyramid_->levels() - 1;
  // The centre in [0, 1)^2 (or the clamp range), shared by both levels.
  const glm::dvec2 reduced(reduce_coordinate(fp.uv.x, wrap_.u), reduce_coordinate(fp.uv.y, wrap_.v));
  const FootprintAxes ax = footprint_axes(fp, tex_->width(), tex_->height());
  long long texels = 0;
  if (!ax.finite()) {
    if (stats) {
      stats->lod = std::numeric_limits<double>::infinity();
      stats->add_level(top, 1.0);
      stats->texels += 4;
    }
    return sample_bilinear(pyramid_->level(top), fp.uv, wrap_);
  }
  const double minor = std::max(ax.minor, ax.major / max_aniso_);
  double lod = lod_from_width(minor);  // -inf for J = 0
  // The clamped ellipse in level-0 texels, scaled by the radius: R^2 (s1^2 u1 u1^T + s2'^2 u2 u2^T).
  const glm::dvec2 u1 = ax.major_dir, u2(-u1.y, u1.x);
  const double a2 = ax.major * ax.major, b2 = minor * minor;
  const double e0[3] = {radius2_ * (a2 * u1.x * u1.x + b2 * u2.x * u2.x),
                        radius2_ * (a2 * u1.x * u1.y + b2 * u2.x * u2.y),
                        radius2_ * (a2 * u1.y * u1.y + b2 * u2.y * u2.y)};
  LevelBlend b = blend_levels(lod, top + 1);
  // Texel cap: move both levels up until the finer one fits (each level up quarters the count).
  Scan fine_scan = scan(b.fine, fp.uv, reduced, e0);
  while (fine_scan.box_texels > max_texels_ && b.fine < top) {
    lod = std::max(lod, double(b.fine)) + 1.0;
    b = blend_levels(lod, top + 1);
    fine_scan = scan(b.fine, fp.uv, reduced, e0);
  }
  if (stats) stats->lod = lod;
  if (fine_scan.box_texels > max_texels_) {  // only at the coarsest level: its bilinear read
    if (stats) {
      stats->add_level(top, 1.0);
      stats->texels += 4;
    }
    return sample_bilinear(pyramid_->level(top), fp.uv, wrap_);
  }
  prefetch(fine_scan);
  Scan coarse_scan;
  if (b.t > 0.0) {
    coarse_scan = scan(b.coarse, fp.uv, reduced, e0);
    prefetch(coarse_scan);
  }
  Texel fine = average(fine_scan, &texels);
  Texel out = fine;
  if (b.t > 0.0) {
    Texel coarse = average(coarse_scan, &texels);
    out = fine + (coarse - fine) * float(b.t);
  }
  if (stats) {
    stats->add_level(b.fine, 1.0 - b.t);
    if (b.t > 0.0) stats->add_level(b.coarse, b.t);
    stats->texels += texels;
  }
  return out;
}

}  // namespace tt
