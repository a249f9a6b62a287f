#include "texture/prefilter/sat_tent_table.h"

#include "texture/core/error.h"
#include "texture/prefilter/sat_axis.h"

namespace tt {
namespace {

// First- and second-order prefixes of a sequence of n cells read by `cell(k)`, into out1/out2 at nodes
// 0..n with stride `stride` (P1(k+1) = P1(k) + v_k, P2(k+1) = P2(k) + P1(k) + v_k / 2).
template <class F>
void prefix_pair(int n, F cell, double* out1, double* out2, size_t stride) {
  double p1 = 0.0, p2 = 0.0;
  out1[0] = out2[0] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double v = cell(k);
    p2 += p1 + 0.5 * v;
    p1 += v;
    out1[size_t(k + 1) * stride] = p1;
    out2[size_t(k + 1) * stride] = p2;
  }
}

}  // namespace

TentTable::TentTable(const Image& img) : w_(img.width), h_(img.height), mean_(texel_mean(img)) {
  if (w_ <= 0 || h_ <= 0) throw Error("tent table: empty image");
  const size_t nodes_x = size_t(w_ + 1);
  for (auto& t : tables_) {
    t.w = w_;
    t.h = h_;
    t.data.assign(nodes_x * size_t(h_ + 1) * 4, 0.0);
  }
  // Pass x: rows of P1x and P2x, H rows of W + 1 nodes, per channel.
  std::vector<double> x1(nodes_x * size_t(h_)), x2(nodes_x * size_t(h_));
  for (int c = 0; c < 4; ++c) {
    for (int y = 0; y < h_; ++y)
      prefix_pair(
          w_, [&](int k) { return double(img.at(k, y)[c]) - mean_[c]; }, &x1[size_t(y) * nodes_x],
          &x2[size_t(y) * nodes_x], 1);
    // Pass y over each node column: S_a1 and S_a2 from the order-a x prefix. Channel c of node (i, j)
    // sits at ((j * (W + 1)) + i) * 4 + c, so the column stride is (W + 1) * 4.
    const size_t stride = nodes_x * 4;
    for (int i = 0; i <= w_; ++i) {
      prefix_pair(
          h_, [&](int k) { return x1[size_t(k) * nodes_x + size_t(i)]; }, &tables_[0].data[size_t(i) * 4 + size_t(c)],
          &tables_[1].data[size_t(i) * 4 + size_t(c)], stride);
      prefix_pair(
          h_, [&](int k) { return x2[size_t(k) * nodes_x + size_t(i)]; }, &tables_[2].data[size_t(i) * 4 + size_t(c)],
          &tables_[3].data[size_t(i) * 4 + size_t(c)], stride);
    }
  }
}

glm::dvec4 TentTable::tent_mean(double cx, double hx, double cy, double hy, WrapMode wrap, long long* nodes) const {
  AxisFunctional fx, fy;
  add_prefix2(fx, cx + hx, w_, wrap.u, 1.0);
  add_prefix2(fx, cx, w_, wrap.u, -2.0);
  add_prefix2(fx, cx - hx, w_, wrap.u, 1.0);
  add_prefix2(fy, cy + hy, h_, wrap.v, 1.0);
  add_prefix2(fy, cy, h_, wrap.v, -2.0);
  add_prefix2(fy, cy - hy, h_, wrap.v, 1.0);
  if (nodes) *nodes += (long long)fx.size() * fy.size();
  glm::dvec4 sum(0.0);
  for (const AxisTerm& ty : fy)
    for (const AxisTerm& tx : fx) {
      const double* s = table(tx.order, ty.order).node(tx.index, ty.index);
      const double w = tx.coeff * ty.coeff;
      for (int c = 0; c < 4; ++c) sum[c] += w * s[c];
    }
  // The mean comes back weighted by the functional of the constant 1 (P1(i) = i, P2(i) = i^2 / 2): the
  // tent's weight inside the wrapped texture, 1 except where Black reads 0.
  auto ones = [](const AxisFunctional& f) {
    double s = 0.0;
    for (const AxisTerm& t : f) s += t.coeff * (t.order == 1 ? double(t.index) : 0.5 * t.index * double(t.index));
    return s;
  };
  return (sum + mean_ * (ones(fx) * ones(fy))) / (hx * hx * hy * hy);
}

}  // namespace tt
