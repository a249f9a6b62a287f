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
  // mix64(seed), for callers that make many streams of one seed (the first step of every stream).
  struct Premixed {
    uint64_t value;
  };
  SampleRng(uint64_t seed, int x, int y, int sample) : SampleRng(Premixed{mix64(seed)}, x, y, sample) {}
  SampleRng(Premixed seed, int x, int y, int sample)
      : state_(mix64(mix64(seed.value ^ (uint64_t(uint32_t(x)) | (uint64_t(uint32_t(y)) << 32))) ^ uint64_t(sample))) {}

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

// The same positions as pixel_sample and lens_sample (the same bits) for one (seed, spp), with what
// depends on those two alone worked out once: the renderer asks for a position per sample.
class PixelSampler {
 public:
  PixelSampler(uint64_t seed, int spp);
  glm::dvec2 pixel(int x, int y, int s) const {
    if (n_ == 1) {  // one sample a pixel: stratified()'s cell is the pixel, ((0 + j) / 1 = j), inline
      SampleRng rng(pixel_.rng, x, y, s);
      const double jx = rng.next();
      return {jx, rng.next()};
    }
    return stratified(x, y, s, pixel_);
  }
  // pixel(x[i], y[i], s) for lanes i < n (n <= kLanes of ray_lanes.h), into px[i] and py[i], the same
  // bits: at one sample a pixel on AVX-512, every lane's hash in vectors (lane_kernels.h's jitter).
  void pixel_lanes(const int* x, const int* y, int n, int s, double* px, double* py) const;
  // The centre of the stratum pixel(x, y, s) jitters inside (for renders whose texture footprints
  // already cover each sample's stratum; see RenderOptions::samples).
  glm::dvec2 pixel_centre(int x, int y, int s) const;
  glm::dvec2 lens(int x, int y, int s) const;

 private:
  struct Dimension {
    SampleRng::Premixed rng;  // the jitter stream's mixed seed
    uint64_t key;             // the strata shuffle's per-render half of its key
  };
  static Dimension dimension(uint64_t seed, uint64_t d);
  glm::dvec2 stratified(int x, int y, int s, const Dimension& dim) const;

  int spp_, n_;                          // n_ = sqrt(spp) when spp is a square, else 0
  Dimension pixel_, lens_, lens_order_;  // dimensions 1, 2 and 3 of the hash
};

}  // namespace tt
