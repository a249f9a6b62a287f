// EWA's kernels (texture/filters/ewa_block.h): the weight against exp, the sums against a direct evaluation in
// double, the masking of texels outside the ellipse, the AVX2 kernels against the scalar ones bit for bit,
// and the lines kernel against the block kernel on a box.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "texture/core/simd_path.h"
#include "texture/filters/ewa_block.h"

namespace tt {
namespace {

simd::EwaBlockView view_for(double alpha) {
  simd::EwaBlockView v{};
  v.exp2_scale = float(-alpha * 1.4426950408889634);
  v.edge = ewa_block_edge(v.exp2_scale);
  return v;
}

// w(r^2) = exp(-alpha r^2) - exp(-alpha). Error sources, for v = exp(-alpha r^2) <= 1: the polynomial's
// 2.2e-7 relative (ewa_block.h), the float rounding of y = -alpha log2(e) r^2 (half an ulp of |y|, which
// moves 2^y by ln 2 |y| 2^-24 relative, |y| <= 1.45 alpha), the rounded exp2_scale and edge (another
// 2^-24, relative), edge (the polynomial's own 2^y at r^2 = 1, so within 2.2e-7 + 2^-24 of exp(-alpha)) and
// the final subtraction (2^-24): 4.2e-7 + alpha 1.2e-7 covers them all.
TEST(EwaBlock, WeightIsTheCutGaussian) {
  for (double alpha : {0.5, 2.0, 4.5, 20.0}) {
    const simd::EwaBlockView v = view_for(alpha);
    const double tol = 4.2e-7 + alpha * 1.2e-7;
    double worst = 0.0;
    for (int k = 0; k <= 100000; ++k) {
      const float r2 = float(k) / 100000.0f;
      const double exact = std::exp(-alpha * double(r2)) - std::exp(-alpha);
      worst = std::max(worst, std::abs(double(ewa_block_weight(v, r2)) - exact));
    }
    EXPECT_LT(worst, tol) << "alpha " << alpha;
    EXPECT_EQ(ewa_block_weight(v, 1.0f), 0.0f) << "the weight must reach 0 at the cut, alpha " << alpha;
    EXPECT_GE(ewa_block_weight(v, 0.999999f), 0.0f);
  }
}

struct Box {
  std::vector<float> texels;  // line-major, 4 floats a texel, inner stride 4 * inner_gap
  double alpha;
  simd::EwaBlockView v;
};

// A random ellipse's box: r^2 = (a d + b e) d + c e^2 positive definite, centre anywhere in the first
// texel, n_inner x n_outer texels, the texels spread `inner_gap` texels apart along the lines.
Box random_box(std::mt19937& rng, int n_inner, int n_outer, int inner_gap) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Box box;
  box.alpha = u(rng) < 0.5 ? 2.0 : 4.5;
  box.v = view_for(box.alpha);
  const double s1 = 0.6 + 3.0 * u(rng), s2 = 0.6 + 3.0 * u(rng), th = 6.3 * u(rng);
  const double cs = std::cos(th), sn = std::sin(th);
  // E = R diag(s1^2, s2^2) R^T, r^2 = x^T E^-1 x.
  const double exx = s1 * s1 * cs * cs + s2 * s2 * sn * sn, eyy = s1 * s1 * sn * sn + s2 * s2 * cs * cs;
  const double exy = (s1 * s1 - s2 * s2) * cs * sn, det = exx * eyy - exy * exy;
  box.v.a = float(eyy / det);
  box.v.b = float(-2.0 * exy / det);
  box.v.c = float(exx / det);
  box.v.n_inner = n_inner;
  box.v.n_outer = n_outer;
  box.v.d0 = float(-0.5 * (n_inner - 1) - u(rng) + 0.5);
  box.v.e0 = float(-0.5 * (n_outer - 1) - u(rng) + 0.5);
  box.v.inner_stride = 4 * inner_gap;
  box.v.outer_stride = 4 * inner_gap * simd::kEwaBlockMax;
  box.texels.resize(size_t(4 * inner_gap * simd::kEwaBlockMax * n_outer));
  for (float& t : box.texels) t = float(u(rng) * 4.0 - 1.0);
  box.v.texels = box.texels.data();
  return box;
}

TEST(EwaBlock, SumsAreTheWeightedTexelsInside) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    Box box = random_box(rng, 1 + trial % simd::kEwaBlockMax, 1 + (trial / 8) % simd::kEwaBlockMax, 1);
    const simd::EwaBlockView& v = box.v;
    simd::EwaBlockSum out;
    ewa_block_scalar(v, out);
    // Direct: the kernel's own r^2 (float, same formula) picks the texels; weights and sums in double.
    double sum[4] = {0, 0, 0, 0}, wsum = 0.0, abs_sum[4] = {0, 0, 0, 0};
    int count = 0;
    for (int o = 0; o < v.n_outer; ++o) {
      const float e = v.e0 + float(o);
      for (int k = 0; k < v.n_inner; ++k) {
        const float d = v.d0 + float(k);
        const float r2 = (v.a * d + v.b * e) * d + (v.c * e) * e;
        const bool in = r2 <= 1.0f;
        ASSERT_EQ(bool(out.inside[o] >> k & 1), in) << trial;
        if (!in) continue;
        ++count;
        const double w = std::exp(-box.alpha * std::max(0.0, double(r2))) - std::exp(-box.alpha);
        wsum += w;
        for (int ch = 0; ch < 4; ++ch) {
          sum[ch] += w * v.texels[o * v.outer_stride + k * v.inner_stride + ch];
          abs_sum[ch] += std::abs(w * v.texels[o * v.outer_stride + k * v.inner_stride + ch]);
        }
      }
    }
    ASSERT_EQ(out.count, count);
    // Weights: 1e-6 each (WeightIsTheCutGaussian's bound at alpha 4.5, rounded up); float sums of at most
    // 64 terms: 64 * 2^-24 of the sum of magnitudes.
    const double rounding = 64.0 * std::ldexp(1.0, -24);
    EXPECT_NEAR(out.wsum, wsum, 1e-6 * count + rounding * wsum) << trial;
    for (int ch = 0; ch < 4; ++ch)
      EXPECT_NEAR(out.sum[ch], sum[ch], 1e-6 * count + rounding * abs_sum[ch]) << trial << " channel " << ch;
  }
}

TEST(EwaBlock, TexelsOutsideTheEllipseNeverReachTheSum) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Box box = random_box(rng, 1 + trial % simd::kEwaBlockMax, simd::kEwaBlockMax, 1);
    simd::EwaBlockSum clean;
    ewa_block_scalar(box.v, clean);
    for (int o = 0; o < box.v.n_outer; ++o)
      for (int k = 0; k < box.v.n_inner; ++k)
        if (!(clean.inside[o] >> k & 1))
          for (int ch = 0; ch < 4; ++ch)
            box.texels[size_t(o * box.v.outer_stride + k * box.v.inner_stride + ch)] =
                (k + ch) % 2 ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::quiet_NaN();
    for (SimdPath path : {SimdPath::Scalar, SimdPath::Avx2}) {
      if (!simd_path_supported(path)) continue;
      simd::EwaBlockSum dirty;
      ewa_block_kernel(path)(box.v, dirty);
      for (int ch = 0; ch < 4; ++ch)
        EXPECT_EQ(std::bit_cast<uint32_t>(dirty.sum[ch]), std::bit_cast<uint32_t>(clean.sum[ch]));
      EXPECT_EQ(dirty.wsum, clean.wsum);
    }
  }
}

// Every shape of box, contiguous lines and strided ones (the column scans of a row-major level).
TEST(EwaBlock, Avx2KernelEqualsScalarBitForBit) {
  if (!simd_path_supported(SimdPath::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU or build";
  const EwaBlockKernel avx2 = ewa_block_kernel(SimdPath::Avx2);
  ASSERT_NE(avx2, &ewa_block_scalar);
  std::mt19937 rng(3);
  int checked_inside = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int gap = trial % 3 == 0 ? 5 : 1;
    Box box = random_box(rng, 1 + trial % simd::kEwaBlockMax, 1 + (trial / 8) % simd::kEwaBlockMax, gap);
    simd::EwaBlockSum a, b;
    ewa_block_scalar(box.v, a);
    avx2(box.v, b);
    ASSERT_EQ(a.count, b.count) << trial;
    checked_inside += a.count;
    for (int o = 0; o < box.v.n_outer; ++o) ASSERT_EQ(a.inside[o], b.inside[o]) << trial;
    for (int ch = 0; ch < 4; ++ch)
      ASSERT_EQ(std::bit_cast<uint32_t>(a.sum[ch]), std::bit_cast<uint32_t>(b.sum[ch])) << trial << " channel " << ch;
    ASSERT_EQ(std::bit_cast<uint32_t>(a.wsum), std::bit_cast<uint32_t>(b.wsum)) << trial;
  }
  EXPECT_GT(checked_inside, 20000);  // the random ellipses do cover their boxes
}

// A box's texels moved to scrambled places (lines 64 texels apart, positions in a shuffled order, as a
// tiled level's parts place them) and read through offsets: on every path, the strided box's bits.
TEST(EwaBlock, OffsetsGiveTheStridedBoxsBits) {
  std::mt19937 rng(31);
  for (SimdPath path : {SimdPath::Scalar, SimdPath::Avx2}) {
    if (!simd_path_supported(path)) continue;
    const EwaBlockKernel kernel = ewa_block_kernel(path);
    for (int trial = 0; trial < 2000; ++trial) {
      const Box box =
          random_box(rng, 1 + trial % simd::kEwaBlockMax, 1 + (trial / 8) % simd::kEwaBlockMax, trial % 2 ? 1 : 3);
      const int ni = box.v.n_inner, no = box.v.n_outer;
      std::vector<uint32_t> inner(32), outer(static_cast<size_t>(no));
      std::iota(inner.begin(), inner.end(), 0u);
      std::shuffle(inner.begin(), inner.end(), rng);
      inner.resize(size_t(ni));
      for (int o = 0; o < no; ++o) outer[size_t(o)] = uint32_t(64 * o);
      std::vector<float> moved(size_t(4 * 64 * no), 7.0f);
      for (int o = 0; o < no; ++o)
        for (int k = 0; k < ni; ++k)
          for (int ch = 0; ch < 4; ++ch)
            moved[4 * (outer[size_t(o)] + inner[size_t(k)]) + size_t(ch)] =
                box.v.texels[o * box.v.outer_stride + k * box.v.inner_stride + ch];
      simd::EwaBlockView v = box.v;
      v.texels = moved.data();
      v.inner_offsets = inner.data();
      v.outer_offsets = outer.data();
      simd::EwaBlockSum a, b;
      kernel(box.v, a);
      kernel(v, b);
      ASSERT_EQ(a.count, b.count) << trial;
      for (int o = 0; o < no; ++o) ASSERT_EQ(a.inside[o], b.inside[o]) << trial;
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_EQ(std::bit_cast<uint32_t>(a.sum[ch]), std::bit_cast<uint32_t>(b.sum[ch])) << trial;
      ASSERT_EQ(std::bit_cast<uint32_t>(a.wsum), std::bit_cast<uint32_t>(b.wsum)) << trial;
    }
  }
}

// Lines of any length and start: n lines of 1-40 positions about a random ellipse's centre, each with its
// own texels (stride 4, strided, or through offsets as a tiled level's lines are read), `inside` bytes
// requested.
struct Lines {
  std::vector<std::vector<float>> texels;
  std::vector<std::vector<uint32_t>> offsets;
  std::vector<simd::EwaLine> lines;
  std::vector<uint8_t> inside;
  double alpha;
  simd::EwaLinesView v;
};

// A lines view with a box's ellipse and weight, no lines yet.
simd::EwaLinesView lines_view_like(const simd::EwaBlockView& box) {
  simd::EwaLinesView v{};
  v.a = box.a;
  v.b = box.b;
  v.c = box.c;
  v.exp2_scale = box.exp2_scale;
  v.edge = box.edge;
  return v;
}

Lines random_lines(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Box shape = random_box(rng, 8, 8, 1);  // borrows its ellipse and weight
  Lines ls;
  ls.alpha = shape.alpha;
  ls.v = lines_view_like(shape.v);
  size_t bytes = 0;
  for (int l = 0; l < n; ++l) {
    simd::EwaLine line{};
    line.count = 1 + int(rng() % 40);
    const unsigned mode = rng() % 3;  // 0: stride 4, 1: stride 12, 2: offsets
    line.stride = mode == 1 ? 12 : 4;
    line.d0 = float(-0.5 * line.count + 2.0 * u(rng) - 1.0);
    line.e = float(8.0 * u(rng) - 4.0);
    ls.texels.emplace_back(size_t(line.stride * line.count) * (mode == 2 ? 3 : 1));
    for (float& t : ls.texels.back()) t = float(u(rng) * 4.0 - 1.0);
    line.texels = ls.texels.back().data();
    ls.offsets.emplace_back();
    if (mode == 2) {  // distinct texels in a scrambled order, as Morton parts are
      for (uint32_t k = 0; k < uint32_t(3 * line.count); ++k) ls.offsets.back().push_back(k);
      std::shuffle(ls.offsets.back().begin(), ls.offsets.back().end(), rng);
      ls.offsets.back().resize(size_t(line.count));
      line.offsets = ls.offsets.back().data();
    }
    ls.lines.push_back(line);
    bytes += size_t(line.count + 7) / 8;
  }
  ls.inside.assign(bytes, 0xff);
  ls.v.lines = ls.lines.data();
  ls.v.n_lines = n;
  ls.v.inside = ls.inside.data();
  return ls;
}

TEST(EwaLines, Avx2KernelEqualsScalarBitForBit) {
  if (!simd_path_supported(SimdPath::Avx2)) GTEST_SKIP() << "no AVX2 on this CPU or build";
  const EwaLinesKernel avx2 = ewa_lines_kernel(SimdPath::Avx2);
  ASSERT_NE(avx2, &ewa_lines_scalar);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 2000; ++trial) {
    Lines a = random_lines(rng, 1 + trial % 12);
    Lines b = a;
    for (size_t l = 0; l < b.lines.size(); ++l) {
      b.lines[l].texels = b.texels[l].data();
      if (b.lines[l].offsets) b.lines[l].offsets = b.offsets[l].data();
    }
    b.v.lines = b.lines.data();
    b.v.inside = b.inside.data();
    simd::EwaBlockSum ra, rb;
    ewa_lines_scalar(a.v, ra);
    avx2(b.v, rb);
    ASSERT_EQ(ra.count, rb.count) << trial;
    ASSERT_EQ(a.inside, b.inside) << trial;
    for (int ch = 0; ch < 4; ++ch)
      ASSERT_EQ(std::bit_cast<uint32_t>(ra.sum[ch]), std::bit_cast<uint32_t>(rb.sum[ch])) << trial;
    ASSERT_EQ(std::bit_cast<uint32_t>(ra.wsum), std::bit_cast<uint32_t>(rb.wsum)) << trial;
  }
}

// Both kernels on every path: the lines kernel on a box's lines (same start, at most 8 positions) gives
// the block kernel's bits, so the filter's choice between them moves no result beyond the texels chosen.
TEST(EwaLines, BoxLinesGiveTheBlockKernelsBits) {
  std::mt19937 rng(17);
  for (SimdPath path : {SimdPath::Scalar, SimdPath::Avx2}) {
    if (!simd_path_supported(path)) continue;
    for (int trial = 0; trial < 1000; ++trial) {
      const Box box =
          random_box(rng, 1 + trial % simd::kEwaBlockMax, 1 + (trial / 8) % simd::kEwaBlockMax, trial % 2 ? 1 : 3);
      std::vector<simd::EwaLine> lines;
      for (int o = 0; o < box.v.n_outer; ++o)
        lines.push_back(
            {box.v.texels + o * box.v.outer_stride, box.v.inner_stride, box.v.n_inner, box.v.d0, box.v.e0 + float(o)});
      simd::EwaLinesView lv = lines_view_like(box.v);
      lv.lines = lines.data();
      lv.n_lines = box.v.n_outer;
      std::vector<uint8_t> inside(size_t(box.v.n_outer));
      lv.inside = inside.data();
      simd::EwaBlockSum rb, rl;
      ewa_block_kernel(path)(box.v, rb);
      ewa_lines_kernel(path)(lv, rl);
      ASSERT_EQ(rb.count, rl.count);
      for (int o = 0; o < box.v.n_outer; ++o) ASSERT_EQ(rb.inside[o], inside[size_t(o)]);
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_EQ(std::bit_cast<uint32_t>(rb.sum[ch]), std::bit_cast<uint32_t>(rl.sum[ch]));
      ASSERT_EQ(std::bit_cast<uint32_t>(rb.wsum), std::bit_cast<uint32_t>(rl.wsum));
    }
  }
}

// Long lines against the definition in double, with the same bounds as SumsAreTheWeightedTexelsInside
// (at most 12 x 40 terms: 512 * 2^-24 of the magnitudes for the float sums).
TEST(EwaLines, SumsAreTheWeightedTexelsInside) {
  std::mt19937 rng(19);
  for (int trial = 0; trial < 500; ++trial) {
    Lines ls = random_lines(rng, 1 + trial % 12);
    simd::EwaBlockSum out;
    ewa_lines_scalar(ls.v, out);
    double sum[4] = {0, 0, 0, 0}, mag[4] = {0, 0, 0, 0}, wsum = 0.0;
    int count = 0;
    for (const simd::EwaLine& line : ls.lines) {
      const float be = ls.v.b * line.e, ce = (ls.v.c * line.e) * line.e;
      for (int k = 0; k < line.count; ++k) {
        const float d = line.d0 + float(k);
        const float r2 = (ls.v.a * d + be) * d + ce;
        if (!(r2 <= 1.0f)) continue;
        ++count;
        const double w = std::exp(-ls.alpha * std::max(0.0, double(r2))) - std::exp(-ls.alpha);
        wsum += w;
        const float* t = line.offsets ? line.texels + 4 * line.offsets[k] : line.texels + k * line.stride;
        for (int ch = 0; ch < 4; ++ch) {
          sum[ch] += w * t[ch];
          mag[ch] += std::abs(w * t[ch]);
        }
      }
    }
    ASSERT_EQ(out.count, count);
    const double rounding = 512.0 * std::ldexp(1.0, -24);
    EXPECT_NEAR(out.wsum, wsum, 1e-6 * count + rounding * wsum) << trial;
    for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(out.sum[ch], sum[ch], 1e-6 * count + rounding * mag[ch]) << trial;
  }
}

}  // namespace
}  // namespace tt
