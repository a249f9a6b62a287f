#pragma once
// Deterministic sample positions: every random number is a hash of (seed, pixel, sample index, dimension),
// so a pixel's samples are the same bits whichever thread renders it and in whatever order.
//
// Pixel samples are stratified and jittered. For spp = n^2 the pixel is cut into an n x n grid, one
// jittered sample per cell. Other counts use Latin-hypercube strata (N-rooks, Shirley 1991): spp columns
// and spp rows with the rows permuted by a per-pixel hashed shuffle, so each sample still owns an area of
// 1/spp and its projections on x and on y are stratified.
#include <cstdint>

#include <glm/vec2.hpp>

namespace tt {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix with full avalanche.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A stream of uniform numbers in [0, 1) keyed by (seed, x, y, sample).
class SampleRng {
 public:
  SampleRng(uint64_t seed, int x, int y, int sample)
      : state_(mix64(mix64(mix64(seed) ^ (uint64_t(uint32_t(x)) | (uint64_t(uint32_t(y)) << 32))) ^ uint64_t(sample))) {}

  uint64_t next_u64() { return state_ = mix64(state_); }
  // 53 random bits: exactly representable, strictly below 1.
  double next() { return double(next_u64() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

// Position of sample `s` of `spp` inside pixel (x, y), in [0, 1)^2 relative to the pixel's corner.
glm::dvec2 pixel_sample(uint64_t seed, int x, int y, int s, int spp);

// A second, independent 2D sample for the lens of sample `s` (stratified the same way).
glm::dvec2 lens_sample(uint64_t seed, int x, int y, int s, int spp);

}  // namespace tt
