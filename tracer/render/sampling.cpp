#include "tracer/render/sampling.h"

#include <algorithm>
#include <cmath>

#include "tracer/packets/lane_kernels.h"

namespace tt {
namespace {

// Entry `s` of a random permutation of 0..n-1 keyed by `key`: a Fisher-Yates shuffle run in full and
// read at one place. n is the sample count, so the O(n) cost is nothing next to tracing n rays.
int permuted(uint64_t key, int s, int n) {
  constexpr int kMax = 1024;
  if (n > kMax) return int(mix64(key ^ uint64_t(s)) % uint64_t(n));  // beyond 1024 spp: jittered rows only
  int p[kMax];
  for (int i = 0; i < n; ++i) p[i] = i;
  uint64_t h = key;
  for (int i = n - 1; i > 0; --i) {
    h = mix64(h);
    int j = int(h % uint64_t(i + 1));
    int t = p[i];
    p[i] = p[j];
    p[j] = t;
  }
  return p[s];
}

// The per-render and the per-pixel half of a pixel's shuffle key for one dimension.
uint64_t dimension_key(uint64_t seed, uint64_t dimension) { return mix64(seed ^ (dimension * 0x8cb92ba72f3d8dd7ull)); }
uint64_t pixel_key(uint64_t dimension_key, int x, int y) {
  return dimension_key ^ mix64(uint64_t(uint32_t(x)) << 32 | uint32_t(y));
}
uint64_t jitter_seed(uint64_t seed, uint64_t dimension) { return seed ^ (dimension * 0xd1b54a32d192ed03ull); }

int square_side(int spp) {
  int n = int(std::lround(std::sqrt(double(spp))));
  return n * n == spp ? n : 0;
}

// Stratum `s` of `spp` jittered by (jx, jy); n the square side of spp (0 if none) and row the Latin
// hypercube row when there is none.
glm::dvec2 stratum(int s, int spp, int n, double jx, double jy, uint64_t row_key) {
  if (n > 0) return {(double(s % n) + jx) / n, (double(s / n) + jy) / n};
  int row = permuted(row_key, s, spp);
  return {(double(s) + jx) / spp, (double(row) + jy) / spp};
}

}  // namespace

glm::dvec2 pixel_sample(uint64_t seed, int x, int y, int s, int spp) { return PixelSampler(seed, spp).pixel(x, y, s); }
glm::dvec2 lens_sample(uint64_t seed, int x, int y, int s, int spp) { return PixelSampler(seed, spp).lens(x, y, s); }

PixelSampler::PixelSampler(uint64_t seed, int spp)
    : spp_(spp),
      n_(square_side(spp)),
      pixel_(dimension(seed, 1)),
      lens_(dimension(seed, 2)),
      lens_order_(dimension(seed, 3)) {}

PixelSampler::Dimension PixelSampler::dimension(uint64_t seed, uint64_t d) {
  return Dimension{{mix64(jitter_seed(seed, d))}, dimension_key(seed, d)};
}

glm::dvec2 PixelSampler::stratified(int x, int y, int s, const Dimension& dim) const {
  SampleRng rng(dim.rng, x, y, s);
  double jx = rng.next(), jy = rng.next();
  return stratum(s, spp_, n_, jx, jy, n_ > 0 ? 0 : pixel_key(dim.key, x, y));
}

void PixelSampler::pixel_lanes(const int* x, const int* y, int n, int s, double* px, double* py) const {
  const auto jitter = lanes::kernels().jitter;
  if (n_ != 1 || !jitter) {
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 p = pixel(x[i], y[i], s);
      px[i] = p.x;
      py[i] = p.y;
    }
    return;
  }
  if (n == kLanes) {
    jitter(pixel_.rng.value, x, y, s, px, py);  // straight into the caller's kLanes entries
    return;
  }
  // The kernel hashes every lane; those past n repeat lane 0.
  int lx[kLanes], ly[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    lx[i] = x[i < n ? i : 0];
    ly[i] = y[i < n ? i : 0];
  }
  double ux[kLanes], uy[kLanes];
  jitter(pixel_.rng.value, lx, ly, s, ux, uy);
  std::copy(ux, ux + n, px);
  std::copy(uy, uy + n, py);
}

glm::dvec2 PixelSampler::pixel_centre(int x, int y, int s) const {
  return stratum(s, spp_, n_, 0.5, 0.5, n_ > 0 ? 0 : pixel_key(pixel_.key, x, y));
}

// The lens strata are handed out in a shuffled order so that a sample's pixel stratum and lens stratum
// are not correlated (sample 0 would otherwise take the first cell of both).
glm::dvec2 PixelSampler::lens(int x, int y, int s) const {
  return stratified(x, y, permuted(pixel_key(lens_order_.key, x, y), s, spp_), lens_);
}

}  // namespace tt
