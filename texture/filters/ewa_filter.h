#pragma once
// `ewa`: the elliptical weighted average (Greene and Heckbert 1986) with Gaussian weights.
//
// The ellipse. In level-0 texels the footprint is M = diag(W, H) * J with semi-axes s1 >= s2 along the
// singular vectors (texture/core/footprint_axes.h). Anisotropy clamp: s2' = max(s2, s1 / max_aniso), so no
// lookup reads more than ~max_aniso texels per minor-axis width. The level is lod = log2(s2'); the two
// levels around it are filtered and blended linearly in lod (continuous across levels, like trilinear).
//
// The weights. In the texels of the level read, the footprint ellipse with semi-axes (s1, s2') (a full
// pixel step, as lod.h measures width) has the quadratic form E_fp = S (s1^2 u1 u1^T + s2'^2 u2 u2^T) S,
// S = diag(level w / W, level h / H). The weight of a texel at offset x from uv is
// exp(-alpha r^2) - exp(-alpha), r^2 = x^T E^-1 x, for r < 1: the Gaussian lowered by its value at the
// cut so that weights reach 0 continuously and a texel entering the ellipse does not pop (a plain cut
// Gaussian jumps by e^-2 of a weight, ~5 % of the contrast at magnification). Read as a Gaussian,
// exp(-alpha r^2) has covariance E / (2 alpha); the lowering narrows it (at alpha = 2 the cut Gaussian's
// variance is 0.55 of the uncut one's).
//
// The radius. `ewa_radius` R scales the footprint ellipse: E_fp above is multiplied by R^2, so the
// weights reach 0 at R pixel steps and the screen-space covariance before the cut is R^2 / (2 alpha) pixel^2
// per axis. The classic R = 1, alpha = 2 gives a standard deviation of 1/2 pixel cut at 2 sigma (0.37
// pixel after the cut); R = 1.5, alpha = 4.5 gives 1/2 pixel cut at 3 sigma, the `gaussian` pixel filter
// (tracer/scene/pixel_filter.h) the renderer then matches. The level does not move with R (lod = log2(s2')), so
// R > 1 reads about R^2 times the texels.
//
// Reconstruction term (the fix of pbrt-v2 issue #25). When J -> 0 the ellipse shrinks below a texel and
// the average would read no texel centre at all (holes) or one (blocky). We therefore add a texel-sized
// Gaussian reconstruction filter of variance (1/2)^2 per axis, in the texels of the level read, to the
// covariance: E / (2 alpha) = E_fp / (2 alpha) + I / 4, i.e. E = E_fp + (alpha / 2) I. Standard
// deviation 1/2 texel is close to the bilinear tent's sqrt(1/6) = 0.41; at the default alpha = 2 the cut
// ellipse at J = 0 is the unit disc, which holds every texel centre within one texel of uv: always the
// nearest one (at most sqrt(2)/2 away) and the four around any point between centres. Because the term
// is a covariance it adds to the footprint's smoothly: for footprints of many texels it changes little.
//
// Guards. NaN or infinite J read the coarsest level (the texture's average). A level whose ellipse's
// bounding box holds more than `ewa_max_texels` texels is replaced by the next coarser one (the cap on
// texels read per lookup is 2 * ewa_max_texels); at the coarsest level a bilinear read. A weight sum of
// zero (possible only for alpha < 1, where the cut disc at J = 0 has radius sqrt(alpha / 2) < sqrt(2) / 2
// and can miss every centre) falls back to bilinear at
// that level, so no lookup divides by zero.
//
// Speed. Both ways of reading a level go through the kernels of texture/filters/ewa_block.h, AVX2 where the CPU has
// it (a scalar fallback with the same bits otherwise): 8 positions of a line a vector, r^2 evaluated
// directly in float, the weight from a polynomial exp (2.2e-7 relative), texels outside the ellipse
// masked, sums kept in float like the texels (at most 2 * ewa_max_texels terms, so the rounding is
// < 1e-4 relative in the worst case and ~1e-6 typically).
//   - The line scan: lines along the ellipse's wider extent (rows or columns), so that a tall thin
//     ellipse (the receding plane's) costs a few long lines rather than many lines of one or two
//     texels; each line's span from its quadratic, its wrapped index found once.
//   - Small ellipses: a level whose box is at most kBlockSide (8) texels along its lines and 8 lines,
//     inside the level, takes the box whole (no span: isotropic footprints have ~16 lines of 0-3 texels
//     a lookup, where the span's square root, rounding and loop exit cost more than the texels).
// Float32 lines are read in place: row-major ones inside the level by stride, tiled ones and lines that
// wrap round the level through the level's address tables (texture/prefilter/level_parts.h). Black lines, lines
// leaving a black axis or beyond the tables' reach, and packed levels are copied (and decoded) first.
// Every layout, storage and counting mode sums the same values in the same order
// (tests/texture/core/texel_layout_test.cpp, texel_format_test.cpp), and the choice between box and span
// depends on geometry only.
#include <optional>
#include <vector>

#include "texture/filters/ewa_block.h"
#include "texture/filters/filter.h"
#include "texture/prefilter/level_parts.h"
#include "texture/prefilter/texture.h"

namespace tt {

class EwaFilter final : public TextureFilter {
 public:
  EwaFilter(TexturePtr tex, const FilterOptions& opt);
  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view kName = "ewa";  // the registry's name
  std::string_view name() const override { return kName; }
  size_t bytes() const override { return pyramid_->bytes(); }

 private:
  // One level's ellipse as scan lines: r^2 = a i^2 + 2 B i o + c o^2 about the centre (ci, co) in texel
  // indices, lines o0..o1 along the outer axis (columns when by_columns, else rows).
  // No default values: scan() sets every member, and lookup() leaves the coarse level's unset when it
  // reads one level only, so no lookup pays for zeroing ~100 bytes it never reads.
  struct Scan {
    const Image* img;
    glm::dvec2 uv;
    double a, B, c, ci, co;
    int64_t n_inner, n_outer, o0, o1;
    int64_t i0, i1;     // the ellipse's bounding box along the lines
    double box_texels;  // texels in the bounding box (with the reconstruction term), for the cap
    Wrap wrap_inner, wrap_outer;
    bool by_columns;
    const LevelParts* parts;  // a float32 level's address tables under the wrap modes, else null
    // A texel's index in the level is outer_part(line) + inner_part(position along it).
    size_t outer_part(int64_t o) const { return by_columns ? img->col_part(o) : img->row_part(o); }
    size_t inner_part(int64_t i) const { return by_columns ? img->row_part(i) : img->col_part(i); }
    // The same from the level's tables (parts non-null): pointers to the parts of line 0 and position 0.
    const uint32_t* outer_parts() const { return by_columns ? parts->col0() : parts->row0(); }
    const uint32_t* inner_parts() const { return by_columns ? parts->row0() : parts->col0(); }
  };
  // The scan of `level` for the level-0 quadratic form e0 (symmetric 2x2: xx, xy, yy) about uv, whose
  // coordinates reduced by the wrap modes are `reduced`.
  Scan scan(int level, glm::dvec2 uv, glm::dvec2 reduced, const double e0[3]) const;
  // Asks the memory system for the scan's lines (no effect on the result).
  void prefetch(const Scan& s) const;
  // The Gaussian-weighted average over the scan. Adds the texels read to *texels.
  Texel average(const Scan& s, long long* texels) const;
  // Whether the scan takes the block kernel: a small ellipse whose box lies inside the level.
  static bool is_block(const Scan& s);
  // The line scan's sums (any ellipse, wrapping, every layout and storage) through the lines kernel;
  // counts its reads in counting mode.
  [[gnu::noinline]] void line_sum(const Scan& s, simd::EwaBlockSum& r) const;
  // The same for a small ellipse inside the level, through the block kernel (texture/filters/ewa_block.h); counts
  // its reads in counting mode.
  void block_sum(const Scan& s, simd::EwaBlockSum& r) const;

  static constexpr int64_t kBlockSide = simd::kEwaBlockMax;  // ellipses whose box is at most this wide along the lines

  TexturePtr tex_;
  const MipPyramid* pyramid_;
  WrapMode wrap_;
  int max_aniso_;
  double alpha_;
  double radius2_;  // ewa_radius squared
  double max_texels_;
  float exp2_scale_;  // the block kernel's weight: 2^(exp2_scale_ r^2) - edge_
  float edge_;
  EwaBlockKernel block_kernel_;
  EwaLinesKernel lines_kernel_;
  std::vector<glm::dvec2> level_scale_;           // level k's size over level 0's, per axis
  std::vector<std::optional<LevelParts>> parts_;  // per level: the tables of a float32 level
};

}  // namespace tt
