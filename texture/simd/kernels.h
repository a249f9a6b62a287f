#pragma once
// The boundary between the batched lookups (texture/batch_lookup.cpp, baseline x86-64) and the SIMD
// kernels (texture/simd/*_avx2.cpp, *_avx512.cpp, compiled with those instruction sets).
//
// Only plain structs and function declarations cross it: nothing here may be an inline function, a
// template or a type with inline members, because a kernel translation unit's copy of such code is
// compiled with AVX instructions and the linker may pick that copy for callers that run before (or
// without) the CPU check. The kernels themselves keep every helper in an anonymous namespace.
//
// What the kernels read: row-major float32 RGBA levels (16 bytes a texel, texel (x, y) at y * W + x,
// fewer than 2^31 texels), repeat wrap on both axes. batch_lookup.cpp checks this before calling.
#include <cstddef>
#include <cstdint>

namespace tt::simd {

struct LevelView {
  const float* texels;  // 4 floats a texel, row-major
  int32_t width;
  int32_t height;
};

// A MIP pyramid's levels, finest first (a single level for the bilinear filter).
struct PyramidView {
  const LevelView* levels;
  int32_t count;   // 1 .. 32
  int32_t width;   // level 0; level k must be max(1, width >> k) x max(1, height >> k), as MipPyramid builds
  int32_t height;
};

// Trilinear from whole footprints: `fps` holds n footprints of 6 doubles each (uv, dx, dy: the layout of
// tt::Footprint), `out` n texels of 4 floats. The level comes from a polynomial log2 (see trilinear_kernel.inc).
void trilinear_footprints_avx2(const PyramidView& p, const double* fps, size_t n, float* out);
void trilinear_footprints_avx512(const PyramidView& p, const double* fps, size_t n, float* out);

// Trilinear at an explicit level per item (u[i], v[i], lod[i]): TrilinearFilter::at_lod, bit for bit.
void trilinear_at_lod_avx2(const PyramidView& p, const double* u, const double* v, const double* lod, size_t n,
                           float* out);
void trilinear_at_lod_avx512(const PyramidView& p, const double* u, const double* v, const double* lod, size_t n,
                             float* out);

// A summed-area table (texture/sat_table.h) as the sat kernel reads it.
struct SatView {
  const void* nodes;  // (width + 1) x (height + 1) nodes, 4 channels each, of `kind`
  int32_t kind;       // 0: uint32, 1: uint64 (every entry below 2^52), 2: double
  int32_t width;      // texels
  int32_t height;
  double scale;       // value = node / scale + offset
  double offset[4];
};

// Box means over [x1, x2] x [y1, y2] (texel units, inside [0, width] x [0, height], non-empty): the
// table bilinearly interpolated at the four corners (exact for piecewise-constant texels), 4 channels in
// one 256-bit vector. One kernel serves the avx2 and avx512 paths.
void sat_boxes_avx2(const SatView& t, const double* x1, const double* x2, const double* y1, const double* y2,
                    size_t n, float* out);

}  // namespace tt::simd
