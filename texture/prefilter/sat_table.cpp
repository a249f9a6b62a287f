#include "texture/prefilter/sat_table.h"

#include <algorithm>
#include <cmath>

#include "texture/core/error.h"
#include "texture/prefilter/sat_axis.h"

namespace tt {
namespace {

bool on_grid(const Image& img, double s) {
  for (const Texel& t : img.texels)
    for (int c = 0; c < 4; ++c) {
      const double v = t[c], k = std::round(v * s);
      if (k < 0.0 || k > s || std::abs(v - k / s) > 1e-6) return false;
    }
  return true;
}

// Sums `value(x, y, c)` into a table of T: S(i+1, j+1) = v + S(i, j+1) + S(i+1, j) - S(i, j), in T
// (modular for the unsigned types, which changes nothing while every entry fits).
template <class T, class F>
PrefixTable<T> build(const Image& img, F value) {
  PrefixTable<T> t;
  t.w = img.width;
  t.h = img.height;
  t.data.assign(size_t(t.w + 1) * size_t(t.h + 1) * 4, T(0));
  for (int y = 0; y < t.h; ++y)
    for (int x = 0; x < t.w; ++x) {
      T* out = t.node(x + 1, y + 1);
      const T *left = t.node(x, y + 1), *up = t.node(x + 1, y), *diag = t.node(x, y);
      for (int c = 0; c < 4; ++c) out[c] = T(value(x, y, c) + left[c] + up[c] - diag[c]);
    }
  return t;
}

// One axis's functional as disjoint node intervals [a, b) with weights (summation by parts):
// sum_k c_k P(t_k) = sum_j (P(t_j) - P(t_{j-1})) * sum_{k >= j} c_k, with t_0 = 0 and P(0) = 0.
struct Segment {
  int a, b;
  double weight;
};

int to_segments(const AxisFunctional& f, Segment* out) {
  std::array<std::pair<int, double>, 24> t{};
  int n = 0;
  for (const AxisTerm& term : f) t[size_t(n++)] = {term.index, term.coeff};
  std::sort(t.begin(), t.begin() + n);
  int m = 0;  // merge equal nodes
  for (int k = 0; k < n; ++k) {
    if (m > 0 && t[size_t(m - 1)].first == t[size_t(k)].first)
      t[size_t(m - 1)].second += t[size_t(k)].second;
    else
      t[size_t(m++)] = t[size_t(k)];
  }
  int s = 0, prev = 0;
  double tail = 0.0;
  for (int k = 0; k < m; ++k) tail += t[size_t(k)].second;
  for (int k = 0; k < m; ++k) {
    const int node = t[size_t(k)].first;
    if (node > prev && tail != 0.0) out[s++] = {prev, node, tail};
    tail -= t[size_t(k)].second;
    prev = std::max(prev, node);
  }
  return s;
}

template <class T>
glm::dvec4 weighted_boxes(const PrefixTable<T>& t, const Segment* sx, int nx, const Segment* sy, int ny) {
  glm::dvec4 sum(0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const T *bd = t.node(sx[i].b, sy[j].b), *ad = t.node(sx[i].a, sy[j].b);
      const T *bc = t.node(sx[i].b, sy[j].a), *ac = t.node(sx[i].a, sy[j].a);
      const double w = sx[i].weight * sy[j].weight;
      for (int c = 0; c < 4; ++c) sum[c] += w * double(T(bd[c] - ad[c] - bc[c] + ac[c]));
    }
  return sum;
}

}  // namespace

SatStorage SummedAreaTable::choose_storage(const Image& img) {
  const double texels = double(img.width) * double(img.height);
  if (255.0 * texels < 4294967296.0 && on_grid(img, 255.0)) return SatStorage::Sum32;
  if (on_grid(img, 65535.0)) return SatStorage::Sum64;
  return SatStorage::Double;
}

SummedAreaTable::SummedAreaTable(const Image& img) : SummedAreaTable(img, choose_storage(img)) {}

SummedAreaTable::SummedAreaTable(const Image& img, SatStorage storage)
    : w_(img.width), h_(img.height), storage_(storage) {
  if (w_ <= 0 || h_ <= 0) throw Error("summed-area table: empty image");
  auto texel = [&](int x, int y, int c) { return double(img.at(x, y)[c]); };
  switch (storage) {
    case SatStorage::Sum32:
      scale_ = 255.0;
      table_ = build<uint32_t>(img, [&](int x, int y, int c) { return uint32_t(std::lround(texel(x, y, c) * 255.0)); });
      break;
    case SatStorage::Sum64:
      scale_ = 65535.0;
      table_ =
          build<uint64_t>(img, [&](int x, int y, int c) { return uint64_t(std::lround(texel(x, y, c) * 65535.0)); });
      break;
    case SatStorage::Double:
      offset_ = texel_mean(img);
      table_ = build<double>(img, [&](int x, int y, int c) { return texel(x, y, c) - offset_[c]; });
      break;
    case SatStorage::Float32:
      table_ = build<float>(img, [&](int x, int y, int c) { return float(texel(x, y, c)); });
      break;
  }
}

glm::dvec4 SummedAreaTable::box_mean(double x1, double x2, double y1, double y2, WrapMode wrap,
                                     long long* nodes) const {
  AxisFunctional fx, fy;
  add_prefix1(fx, x2, w_, wrap.u, 1.0);
  add_prefix1(fx, x1, w_, wrap.u, -1.0);
  add_prefix1(fy, y2, h_, wrap.v, 1.0);
  add_prefix1(fy, y1, h_, wrap.v, -1.0);
  Segment sx[24], sy[24];
  const int nx = to_segments(fx, sx), ny = to_segments(fy, sy);
  if (nodes) *nodes += 4LL * nx * ny;
  const glm::dvec4 sum = std::visit([&](const auto& t) { return weighted_boxes(t, sx, nx, sy, ny); }, table_);
  // The subtracted mean comes back weighted by the functional of the constant 1 (P1(i) = i): the
  // rectangle's area inside the wrapped texture, which is all of it except where Black reads 0.
  double ones_x = 0.0, ones_y = 0.0;
  for (int i = 0; i < nx; ++i) ones_x += sx[i].weight * (sx[i].b - sx[i].a);
  for (int j = 0; j < ny; ++j) ones_y += sy[j].weight * (sy[j].b - sy[j].a);
  const double area = (x2 - x1) * (y2 - y1);
  return (sum / scale_ + offset_ * (ones_x * ones_y)) / area;
}

size_t SummedAreaTable::bytes() const {
  return std::visit([](const auto& t) { return t.data.size() * sizeof(t.data[0]); }, table_);
}

const void* SummedAreaTable::nodes() const {
  return std::visit([](const auto& t) -> const void* { return t.data.data(); }, table_);
}

std::string SummedAreaTable::element() const {
  switch (storage_) {
    case SatStorage::Sum32: return "uint32 x 4";
    case SatStorage::Sum64: return "uint64 x 4";
    case SatStorage::Double: return "float64 x 4 (mean subtracted)";
    case SatStorage::Float32: return "float32 x 4";
  }
  return "";
}

}  // namespace tt
