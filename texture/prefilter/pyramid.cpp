#include "texture/prefilter/pyramid.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <limits>
#include <cmath>

#include <glm/common.hpp>

#include "texture/core/parallel.h"

namespace tt {
namespace {
constexpr float kHuge = std::numeric_limits<float>::max();
const Texel kNoRingingAbove(kHuge, kHuge, kHuge, 1.0f);  // RGB unbounded above, alpha at most 1
}  // namespace

Image downsample(const Image& src, int new_w, int new_h, PyramidKernel filter, WrapMode wrap) {
  const auto tx = resample_taps(filter, src.width, new_w, wrap.u);
  const auto ty = resample_taps(filter, src.height, new_h, wrap.v);
  const bool ringing = filter == PyramidKernel::Lanczos3 || filter == PyramidKernel::Kaiser;
  // Accumulate in double so that long taps (4096 -> 1) stay exact to float precision.
  auto apply = [](const std::vector<ResampleTap>& taps, auto&& texel_at) {
    glm::dvec4 sum(0.0);
    for (const ResampleTap& t : taps)
      if (t.index >= 0) sum += t.weight * glm::dvec4(texel_at(t.index));
    return sum;
  };
  Image mid(new_w, src.height);  // pass 1: x
  parallel_for(0, src.height, [&](int y) {
    for (int x = 0; x < new_w; ++x)
      mid.at(x, y) = Texel(apply(tx[size_t(x)], [&](int i) -> const Texel& { return src.at(i, y); }));
  });
  Image dst(new_w, new_h);  // pass 2: y
  parallel_for(0, new_h, [&](int y) {
    for (int x = 0; x < new_w; ++x) {
      Texel t(apply(ty[size_t(y)], [&](int i) -> const Texel& { return mid.at(x, i); }));
      // Negative lobes can ring below zero: light and coverage cannot be negative (see pyramid_kernel.h).
      if (ringing) t = glm::clamp(t, Texel(0.0f), kNoRingingAbove);
      dst.at(x, y) = t;
    }
  });
  return dst;
}

int mip_level_count(int w, int h) {
  unsigned m = unsigned(std::max(1, std::max(w, h)));
  return int(std::bit_width(m));  // floor(log2(m)) + 1
}

MipPyramid::MipPyramid(const Image& base, PyramidKernel filter, WrapMode wrap, TexelLayout layout, TexelFormat format)
    : base_(&base), filter_(filter) {
  const auto start = std::chrono::steady_clock::now();
  const int n = mip_level_count(base.width, base.height);
  coarser_.reserve(size_t(n - 1));
  const Image* prev = &base;
  for (int i = 1; i < n; ++i) {
    coarser_.push_back(downsample(*prev, std::max(1, prev->width / 2), std::max(1, prev->height / 2), filter, wrap));
    prev = &coarser_.back();
  }
  if (layout != base.layout || format != base.format) {  // built in row-major float32, then reordered
    base_copy_ = stored_as(base, layout, format);        // (the same bits) and rounded (format)
    base_ = &base_copy_;
    for (Image& l : coarser_) l = stored_as(l, layout, format);
  }
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

size_t MipPyramid::texel_count() const {
  size_t n = base_->texel_count();
  for (const Image& l : coarser_) n += l.texel_count();
  return n;
}

size_t MipPyramid::bytes() const {  // storage, tile padding included
  size_t n = base_->bytes();
  for (const Image& l : coarser_) n += l.bytes();
  return n;
}

}  // namespace tt
