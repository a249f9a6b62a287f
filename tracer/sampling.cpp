#include "tracer/sampling.h"

#include <cmath>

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

uint64_t pixel_key(uint64_t seed, int x, int y, uint64_t dimension) {
  return mix64(seed ^ (dimension * 0x8cb92ba72f3d8dd7ull)) ^ mix64(uint64_t(uint32_t(x)) << 32 | uint32_t(y));
}

glm::dvec2 stratified(uint64_t seed, int x, int y, int s, int spp, uint64_t dimension) {
  SampleRng rng(seed ^ (dimension * 0xd1b54a32d192ed03ull), x, y, s);
  double jx = rng.next(), jy = rng.next();
  int n = int(std::lround(std::sqrt(double(spp))));
  if (n * n == spp) return {(double(s % n) + jx) / n, (double(s / n) + jy) / n};
  int row = permuted(pixel_key(seed, x, y, dimension), s, spp);
  return {(double(s) + jx) / spp, (double(row) + jy) / spp};
}

}  // namespace

glm::dvec2 pixel_sample(uint64_t seed, int x, int y, int s, int spp) { return stratified(seed, x, y, s, spp, 1); }
// The lens strata are handed out in a shuffled order so that a sample's pixel stratum and lens stratum
// are not correlated (sample 0 would otherwise take the first cell of both).
glm::dvec2 lens_sample(uint64_t seed, int x, int y, int s, int spp) {
  return stratified(seed, x, y, permuted(pixel_key(seed, x, y, 3), s, spp), spp, 2);
}

}  // namespace tt
