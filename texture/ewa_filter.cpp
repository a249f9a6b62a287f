#include "texture/ewa_filter.h"

#include <algorithm>
#include <cmath>

#include "texture/footprint_axes.h"
#include "texture/lod.h"
#include "texture/sample.h"

namespace tt {

EwaFilter::EwaFilter(TexturePtr tex, const FilterOptions& opt)
    : tex_(std::move(tex)),
      pyramid_(&tex_->pyramid(opt.mip_filter, opt.wrap, opt.texel_layout)),
      wrap_(opt.wrap),
      max_aniso_(std::max(1, opt.max_aniso)),
      alpha_(opt.ewa_alpha > 0.0 ? opt.ewa_alpha : 2.0),
      max_texels_(std::max(16, opt.ewa_max_texels)) {
  const double edge = std::exp(-alpha_);  // weights fall to 0 at r = 1: no pop as a texel enters
  for (int i = 0; i <= kWeightTableSize; ++i)
    weights_[i] = float(std::exp(-alpha_ * double(i) / kWeightTableSize) - edge);
  weights_[kWeightTableSize + 1] = 0.0f;
}

float EwaFilter::weight(float r2) const {
  const float t = r2 * float(kWeightTableSize);
  const int i = int(t);  // r2 in [0, 1]: i in [0, kWeightTableSize]
  return weights_[i] + (t - float(i)) * (weights_[i + 1] - weights_[i]);
}

namespace {

// The level's quadratic form E = S e0 S + (alpha / 2) I, with S = diag(sx, sy).
struct LevelForm {
  double xx, xy, yy;
};

LevelForm level_form(const double e0[3], double sx, double sy, double alpha) {
  return {e0[0] * sx * sx + 0.5 * alpha, e0[1] * sx * sy, e0[2] * sy * sy + 0.5 * alpha};
}

}  // namespace

double EwaFilter::box_texels(int level, const double e0[3]) const {
  const Image& img = pyramid_->level(level);
  const LevelForm e = level_form(e0, double(img.width) / tex_->width(), double(img.height) / tex_->height(), alpha_);
  // The ellipse x^T E^-1 x <= 1 spans +-sqrt(E_xx) in x and +-sqrt(E_yy) in y.
  return (2.0 * std::sqrt(e.xx) + 1.0) * (2.0 * std::sqrt(e.yy) + 1.0);
}

Texel EwaFilter::at_level(int level, glm::dvec2 uv, const double e0[3], long long* texels) const {
  const Image& img = pyramid_->level(level);
  const LevelForm e = level_form(e0, double(img.width) / tex_->width(), double(img.height) / tex_->height(), alpha_);
  // Inverse of E: the coefficients of r^2 = A x^2 + 2 B x y + C y^2. det >= (alpha/2)^2 > 0.
  const double det = e.xx * e.yy - e.xy * e.xy;
  const double A = e.yy / det, B = -e.xy / det, C = e.xx / det;
  const double cx = reduce_coordinate(uv.x, wrap_.u) * img.width - 0.5;  // centre in texel-index units
  const double cy = reduce_coordinate(uv.y, wrap_.v) * img.height - 0.5;
  const double half_y = std::sqrt(e.yy);
  const auto y0 = int64_t(std::ceil(cy - half_y)), y1 = int64_t(std::floor(cy + half_y));
  glm::vec4 sum(0.0f);
  float wsum = 0.0f;
  long long read = 0;
  for (int64_t y = y0; y <= y1; ++y) {
    const double dy = double(y) - cy;
    // The row's span: A dx^2 + 2 B dy dx + C dy^2 <= 1, a quadratic in dx.
    const double disc = B * B * dy * dy - A * (C * dy * dy - 1.0);
    if (disc < 0.0) continue;
    const double root = std::sqrt(disc);
    const auto x0 = int64_t(std::ceil(cx + (-B * dy - root) / A));
    const auto x1 = int64_t(std::floor(cx + (-B * dy + root) / A));
    const int64_t yi = wrap_index(y, img.height, wrap_.v);  // -1: a black row (its weights still count)
    const bool inside = x0 >= 0 && x1 < img.width;          // no wrapping along this row
    // r^2 at x0 and its forward difference: r^2(dx + 1) - r^2(dx) = A (2 dx + 1) + 2 B dy.
    const double dx0 = double(x0) - cx;
    double r2 = A * dx0 * dx0 + 2.0 * B * dx0 * dy + C * dy * dy;
    double step = A * (2.0 * dx0 + 1.0) + 2.0 * B * dy;
    for (int64_t x = x0; x <= x1; ++x, r2 += step, step += 2.0 * A) {
      if (!(r2 <= 1.0)) continue;  // the span's ends may round just outside the ellipse
      const float w = weight(float(std::max(r2, 0.0)));
      wsum += w;
      ++read;
      if (yi < 0) continue;
      const int64_t xi = inside ? x : wrap_index(x, img.width, wrap_.u);
      if (xi < 0) continue;
      const Texel& t = img.texels[img.index(xi, yi)];
      note_read(&t, sizeof(Texel));
      sum += w * t;
    }
  }
  if (texels) *texels += read;
  if (!(wsum > 0.0)) {
    if (texels) *texels += 4;
    return sample_bilinear(img, uv, wrap_);
  }
  return sum / wsum;
}

Texel EwaFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  const int top = pyramid_->levels() - 1;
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
  // The clamped ellipse in level-0 texels: s1^2 u1 u1^T + s2'^2 u2 u2^T.
  const glm::dvec2 u1 = ax.major_dir, u2(-u1.y, u1.x);
  const double a2 = ax.major * ax.major, b2 = minor * minor;
  const double e0[3] = {a2 * u1.x * u1.x + b2 * u2.x * u2.x, a2 * u1.x * u1.y + b2 * u2.x * u2.y,
                        a2 * u1.y * u1.y + b2 * u2.y * u2.y};
  LevelBlend b = blend_levels(lod, top + 1);
  // Texel cap: move both levels up until the finer one fits (each level up quarters the count).
  while (b.fine < top && box_texels(b.fine, e0) > max_texels_) {
    lod = std::max(lod, double(b.fine)) + 1.0;
    b = blend_levels(lod, top + 1);
  }
  if (stats) stats->lod = lod;
  if (box_texels(b.fine, e0) > max_texels_) {  // only at the coarsest level: its bilinear read
    if (stats) {
      stats->add_level(top, 1.0);
      stats->texels += 4;
    }
    return sample_bilinear(pyramid_->level(top), fp.uv, wrap_);
  }
  Texel fine = at_level(b.fine, fp.uv, e0, &texels);
  Texel out = fine;
  if (b.t > 0.0) {
    Texel coarse = at_level(b.coarse, fp.uv, e0, &texels);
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
