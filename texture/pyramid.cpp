#include "texture/pyramid.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include <tbb/parallel_for.h>

namespace tt {
namespace {

// One source interval's contribution to a destination texel: index into the source and its weight.
struct Tap {
  int index;
  double weight;
};

// For an axis of n source texels resampled to m <= n, the taps of each destination texel: the source
// texels overlapping [i * n / m, (i + 1) * n / m), weighted by overlap / (n / m). Computed in integer
// units of 1/m so that the boundaries are exact.
std::vector<std::vector<Tap>> box_taps(int n, int m) {
  std::vector<std::vector<Tap>> taps(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    int64_t lo = int64_t(i) * n, hi = int64_t(i + 1) * n;  // interval in units of 1/m source texels
    for (int64_t s = lo / m; s * m < hi; ++s) {
      int64_t a = std::max(lo, s * m), b = std::min(hi, (s + 1) * m);
      if (b > a) taps[size_t(i)].push_back({int(s), double(b - a) / double(n)});
    }
  }
  return taps;
}

}  // namespace

Image box_downsample(const Image& src, int new_w, int new_h) {
  const auto tx = box_taps(src.width, new_w);
  const auto ty = box_taps(src.height, new_h);
  // Pass 1: x. Accumulate in double so that long taps (4096 -> 1) stay exact to float precision.
  Image mid(new_w, src.height);
  tbb::parallel_for(0, src.height, [&](int y) {
    for (int x = 0; x < new_w; ++x) {
      glm::dvec4 sum(0.0);
      for (const Tap& t : tx[size_t(x)]) sum += t.weight * glm::dvec4(src.at(t.index, y));
      mid.at(x, y) = Texel(sum);
    }
  });
  // Pass 2: y.
  Image dst(new_w, new_h);
  tbb::parallel_for(0, new_h, [&](int y) {
    for (int x = 0; x < new_w; ++x) {
      glm::dvec4 sum(0.0);
      for (const Tap& t : ty[size_t(y)]) sum += t.weight * glm::dvec4(mid.at(x, t.index));
      dst.at(x, y) = Texel(sum);
    }
  });
  return dst;
}

int mip_level_count(int w, int h) {
  unsigned m = unsigned(std::max(1, std::max(w, h)));
  return int(std::bit_width(m));  // floor(log2(m)) + 1
}

MipPyramid::MipPyramid(const Image& base) : base_(&base) {
  const int n = mip_level_count(base.width, base.height);
  coarser_.reserve(size_t(n - 1));
  const Image* prev = &base;
  for (int i = 1; i < n; ++i) {
    coarser_.push_back(box_downsample(*prev, std::max(1, prev->width / 2), std::max(1, prev->height / 2)));
    prev = &coarser_.back();
  }
}

size_t MipPyramid::texel_count() const {
  size_t n = base_->texel_count();
  for (const Image& l : coarser_) n += l.texel_count();
  return n;
}

size_t MipPyramid::bytes() const { return texel_count() * kBytesPerTexel; }

}  // namespace tt
