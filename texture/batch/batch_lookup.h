#pragma once
// Batched lookups: a span of footprints in, a span of colours out (TextureFilter::lookup_batch), through
// the filter's SIMD kernel where it has one (TextureFilter::batch_plan, in the filter's own files) and
// through TextureFilter::lookup everywhere else. BatchLookup keeps one filter's plan for many batches.
//
// Contract. out[i] is filter.lookup(fps[i]) for every i, within these bounds (tests/texture/batch/
// batch_lookup_test.cpp checks them on random and degenerate footprints for every path the CPU has):
//   bilinear, trilinear, aniso
//                     bit for bit: the kernels repeat the scalar path's double and float operations in
//                     its order (no fused multiply-add), trilinear's lod through the same polynomial log2
//                     (texture/core/lod.h, log2_normal), and take aniso's probe plan from AnisoFilter.
//   sat               within one float ulp of each channel (2^-22 * max(1, |texel|) is asserted): boxes
//                     inside the table ([0, W] x [0, H] after footprint_rect, the scalar filter's rectangle)
//                     interpolate the table at their four corners where the scalar path sums exact integer
//                     boxes; the double means differ by ~1e-16 of the largest entry over the box's area,
//                     which can flip one float rounding. Boxes across a wrap boundary, NaN / infinite J
//                     and the Float32 storage take lookup.
//   any other filter  bit for bit: the scalar loop.
// LookupStats are not filled (use lookup for statistics). Thread-safe like lookup: the filter is only
// read and the kernels keep their scratch on the stack.
//
// What runs in SIMD: bilinear, trilinear and aniso on float32 RGBA levels, row-major or (trilinear and
// aniso: bilinear reads the base texture, always row-major) tiled (texture/core/texel_layout.h; every level in
// one layout), with fewer than 2^31 stored texels and the sizes
// MipPyramid builds, repeat wrap on both axes; sat on its table's integer and double storages under any
// wrap. Half and srgb8 levels (FilterOptions::texel_format), other wrap modes and filters without a kernel
// take the scalar loop, with the same results.
//
// Dispatch. The library is built for baseline x86-64; the AVX2 and AVX-512 kernels live in their own
// translation units (texture/filters/simd/) built with those instruction sets and are called only for a path
// texture/core/simd_path.h reports as supported. Tests and benchmarks pass a path explicitly to compare
// all of them in one process.
#include <memory>
#include <span>

#include "texture/core/simd_path.h"
#include "texture/filters/filter.h"

namespace tt {

// filter.lookup_batch with its decisions made once: which kernel, and the levels or table it reads. For
// callers that filter many small batches of one filter (the renderer's 64-ray blocks), where redoing the
// checks and the level views per call would cost more than the lookups. The filter must outlive it.
class BatchLookup {
 public:
  explicit BatchLookup(const TextureFilter& filter, SimdPath path = active_simd_path());
  ~BatchLookup();
  BatchLookup(BatchLookup&&) noexcept;
  // out[i] = filter.lookup_batch(fps, out, path)'s out[i], bit for bit.
  void operator()(std::span<const Footprint> fps, std::span<Texel> out) const;
  // The same for n footprints held field by field (out.size() must be n): out[i] is the operator above's
  // result for fps[i], bit for bit. Trilinear and bilinear kernels read the fields in place.
  void operator()(const FootprintColumns& fps, size_t n, std::span<Texel> out) const;

 private:
  const TextureFilter* filter_;
  std::unique_ptr<const BatchPlan> plan_;  // null: lookup, one footprint at a time
};

// Whether filter.lookup_batch runs through a SIMD kernel (false: the scalar loop), for `path`.
bool batch_has_kernel(const TextureFilter& filter, SimdPath path = active_simd_path());

}  // namespace tt
