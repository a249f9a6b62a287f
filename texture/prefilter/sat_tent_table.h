#pragma once
// The second-order summed-area table (Heckbert 1986, "Filtering by repeated integration"): a tent filter
// over a rectangle at constant cost.
//
// A tent of half-width h is the convolution of two boxes of width h, so its integral against f is the
// second difference of the twice-integrated f:  integral f(t) (h - |t - c|) / h^2 dt
//   = (P2(c + h) - 2 P2(c) + P2(c - h)) / h^2,   per axis, and the product of the two in 2D.
// In 2D the twice-integrated image at a fractional point needs the mixed tables S_ab = P_a(x) P_b(y),
// a, b in {1, 2} (texture/prefilter/sat_axis.h gives P2 between nodes from P2 and P1), so four tables of
// (W + 1) x (H + 1) nodes are kept; the lookup reads, per axis, 3 second-order prefixes of <= 3 node
// terms each (more across wrap boundaries) and combines them in a tensor product: exact, like the box
// table, for piecewise-constant texels at any fractional centre and width, under every wrap mode.
//
// Storage: double with the per-channel mean subtracted (Hensley et al. 2005). Second-order sums grow like
// (W H)^2 / 4 times the texel values, which in integers overflows 64 bits at 4096^2 for 16-bit data, so
// there is no integer path here; the mean subtraction keeps entries small, and the tests hold the result to
// 1e-6 relative of brute-force summation. 4 tables x 4 channels x 8 bytes = 128 bytes per node.
#include <array>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "texture/image/image.h"
#include "texture/prefilter/sat_table.h"
#include "texture/core/wrap.h"

namespace tt {

class TentTable {
 public:
  explicit TentTable(const Image& img);

  // Mean of the texture under the separable tent centred at (cx, cy) with half-widths hx, hy (texel
  // units; finite, > 0). Adds the table nodes read to *nodes when given.
  glm::dvec4 tent_mean(double cx, double hx, double cy, double hy, WrapMode wrap, long long* nodes = nullptr) const;

  int width() const { return w_; }
  int height() const { return h_; }
  size_t entries() const { return entries_for(w_, h_); }
  size_t bytes() const { return bytes_for(w_, h_); }
  static size_t entries_for(int w, int h) { return 4 * size_t(w + 1) * size_t(h + 1); }
  static size_t bytes_for(int w, int h) { return entries_for(w, h) * 4 * sizeof(double); }
  static std::string element() { return "float64 x 4 (mean subtracted), orders (1,1) (1,2) (2,1) (2,2)"; }

 private:
  const PrefixTable<double>& table(int ox, int oy) const { return tables_[size_t((ox - 1) * 2 + (oy - 1))]; }

  int w_, h_;
  glm::dvec4 mean_;
  std::array<PrefixTable<double>, 4> tables_;  // S11, S12, S21, S22
};

}  // namespace tt
