#pragma once
// The boundary between the batched lookups (texture/batch/batch_lookup.cpp, baseline x86-64) and the SIMD
// kernels (texture/filters/simd/*_avx2.cpp, *_avx512.cpp, compiled with those instruction sets).
//
// Only plain structs and function declarations cross it: nothing here may be an inline function, a
// template or a type with inline members, because a kernel translation unit's copy of such code is
// compiled with AVX instructions and the linker may pick that copy for callers that run before (or
// without) the CPU check. The kernels themselves keep every helper in an anonymous namespace.
//
// What the kernels read: float32 RGBA levels (16 bytes a texel, fewer than 2^31 stored), row-major
// (texel (x, y) at y * W + x) or, for the trilinear kernels, every level tiled as texture/core/texel_layout.h
// lays them out (8 x 8 tiles, Morton order inside); repeat wrap on both axes. batch_lookup.cpp checks
// this before calling.
#include <cstddef>
#include <cstdint>

namespace tt::simd {

struct LevelView {
  const float* texels;  // 4 floats a texel, in the pyramid's layout
  int32_t width;
  int32_t height;
};

// A MIP pyramid's levels, finest first (a single level for the bilinear filter).
struct PyramidView {
  const LevelView* levels;
  int32_t count;  // 1 .. 32
  int32_t width;  // level 0; level k must be max(1, width >> k) x max(1, height >> k), as MipPyramid builds
  int32_t height;
  int32_t tiled;  // 0: every level row-major; 1: every level in 8 x 8 Morton tiles (trilinear kernels only)
};

// Trilinear from whole footprints: `fps` holds n footprints of 6 doubles each (uv, dx, dy: the layout of
// tt::Footprint), `out` n texels of 4 floats. The level comes from a polynomial log2 (see trilinear_kernel.inc).
void trilinear_footprints_avx2(const PyramidView& p, const double* fps, size_t n, float* out);
void trilinear_footprints_avx512(const PyramidView& p, const double* fps, size_t n, float* out);

// The same from footprints field by field: field[f][i] is field f of item i, in tt::Footprint's order
// (u, v, du/dx, dv/dx, du/dy, dv/dy). Bit for bit the results of the interleaved entry.
struct FootprintFields {
  const double* field[6];
};
void trilinear_fields_avx2(const PyramidView& p, const FootprintFields& fps, size_t n, float* out);
void trilinear_fields_avx512(const PyramidView& p, const FootprintFields& fps, size_t n, float* out);

// Trilinear at an explicit level per item (u[i], v[i], lod[i]): TrilinearFilter::at_lod, bit for bit.
void trilinear_at_lod_avx2(const PyramidView& p, const double* u, const double* v, const double* lod, size_t n,
                           float* out);
void trilinear_at_lod_avx512(const PyramidView& p, const double* u, const double* v, const double* lod, size_t n,
                             float* out);

// A summed-area table (texture/prefilter/sat_table.h) as the sat kernel reads it.
struct SatView {
  const void* nodes;  // (width + 1) x (height + 1) nodes, 4 channels each, of `kind`
  int32_t kind;       // 0: uint32, 1: uint64 (every entry below 2^52), 2: double
  int32_t width;      // texels
  int32_t height;
  double scale;  // value = node / scale + offset
  double offset[4];
};

// Box means over [x1, x2] x [y1, y2] (texel units, inside [0, width] x [0, height], non-empty): the
// table bilinearly interpolated at the four corners (exact for piecewise-constant texels), 4 channels in
// one 256-bit vector. One kernel serves the avx2 and avx512 paths.
void sat_boxes_avx2(const SatView& t, const double* x1, const double* x2, const double* y1, const double* y2, size_t n,
                    float* out);

// EWA's small-ellipse block (texture/filters/ewa_block.h): Gaussian-weighted sums over a box of at most
// kEwaBlockMax x kEwaBlockMax texels. The AVX2 kernel and the scalar one (texture/filters/ewa_block.cpp) round
// the same operations in the same order, so they agree bit for bit (tests/texture/filters/ewa_block_test.cpp).
inline constexpr int kEwaBlockMax = 8;

struct EwaBlockView {
  const float* texels;     // the box's first texel (line 0, position 0), 4 floats
  ptrdiff_t inner_stride;  // floats from a texel to the next along a line
  ptrdiff_t outer_stride;  // floats from a line to the next
  int32_t n_inner;         // texels a line, 1 .. kEwaBlockMax
  int32_t n_outer;         // lines, 1 .. kEwaBlockMax
  // r^2 at position k of line o: (a d + b e) d + c e^2, d = d0 + k, e = e0 + o (offsets from the centre)
  float a, b, c, d0, e0;
  float exp2_scale;  // -alpha log2(e): exp(-alpha r^2) = 2^(exp2_scale r^2)
  float edge;        // exp(-alpha) as the kernels compute it (ewa_block_edge), subtracted: w(1) = 0
  // Null, or texel (o, k) at texels + 4 (outer_offsets[o] + inner_offsets[k]), the strides unused: a tiled
  // level read in place through its part tables (texture/prefilter/level_parts.h). Both or neither.
  const uint32_t* inner_offsets = nullptr;
  const uint32_t* outer_offsets = nullptr;
};

// The weight's 2^f polynomial (texture/filters/ewa_block.h), constant term first, and the shift that rounds a
// float to an integer.
inline constexpr float kExp2Poly[6] = {1.0000001192092896f,  0.6931469440460205f,   0.24022121727466583f,
                                       0.05550742521882057f, 0.009675459936261177f, 0.0013266970636323094f};
inline constexpr float kExp2Shift = 12582912.0f;  // 1.5 * 2^23

struct EwaBlockSum {
  float sum[4];                  // sum of w * texel over the texels with r^2 <= 1
  float wsum;                    // sum of their weights
  int32_t count;                 // how many
  uint8_t inside[kEwaBlockMax];  // per line (the first n_outer), bit k: position k has r^2 <= 1
};

void ewa_block_avx2(const EwaBlockView& v, EwaBlockSum& out);

// EWA's line scan (texture/filters/ewa_block.h): lines of any length, each with its own start. Position k of a
// line is d = d0 + k along it and e across; the sums are the block kernel's, position k accumulating in
// lane k mod 8, so a set of lines of equal d0 and at most 8 positions gives the block kernel's bits.
struct EwaLine {
  const float* texels;  // the line's first position, 4 floats a texel (with offsets: the line's base)
  ptrdiff_t stride;     // floats from a position to the next (without offsets)
  int32_t count;        // positions, >= 1
  float d0, e;
  // Null, or position k's texel at texels + 4 offsets[k]: a line of a tiled level read in place, the
  // offsets its column (or row) parts (texture/prefilter/level_parts.h). The texels summed are the same.
  const uint32_t* offsets = nullptr;
};

// Position k's first float.
inline const float* ewa_texel(const EwaLine& line, int k) {
  return line.offsets ? line.texels + 4 * ptrdiff_t(line.offsets[k]) : line.texels + ptrdiff_t(k) * line.stride;
}

struct EwaLinesView {
  const EwaLine* lines;
  int32_t n_lines;
  float a, b, c;           // r^2 = (a d + b e) d + c e^2
  float exp2_scale, edge;  // as EwaBlockView's
  uint8_t* inside;         // null, or (count + 7) / 8 bytes a line, consecutive: bit k of byte j is position 8 j + k
};

void ewa_lines_avx2(const EwaLinesView& v, EwaBlockSum& out);  // out.inside is not written

// The single lookups' fast read (texture/filters/basic_filters.h, FastLevels): one float32 level, its size and its
// address tables (texture/prefilter/level_parts.h) under the filter's wrap modes.
struct FastLevel {
  const float* texels;   // 4 floats a texel
  double width, height;  // adjacent: the read loads them as one SSE2 pair
  const uint32_t* rows;  // texel (x, y) at texels + 4 (rows[y] + cols[x]), x and y in the tables' range
  const uint32_t* cols;
};

// A filter's fast levels, finest first, and what the lookup needs besides.
struct FastRead {
  const FastLevel* levels;
  int32_t count;
  int32_t width, height;   // level 0, for the lod
  int32_t wrap_u, wrap_v;  // tt::Wrap's values: 0 repeat, 1 clamp, 2 mirror (never 3, black)
};

// A texel's four floats as the bits of two doubles, (r, g) and (b, a): returned in two xmm registers, as
// tt::Texel is (two SSE eightbytes), so that a filter's lookup passes the result on with std::bit_cast and
// no store and reload (a returned __m128 would be spilled and reloaded to split it).
struct TexelBits {
  double lo, hi;
};

// The fast reads with SSE4.1's floor and AVX's three-operand forms (texture/filters/simd/fast_read_avx2.cpp), bit
// for bit basic_filters.cpp's baseline ones; the filters take them where the CPU has AVX2.
//   bilinear_read_avx2        BilinearFilter::lookup at uv = (uv[0], uv[1]), on levels[0]
//   trilinear_read_avx2       TrilinearFilter::lookup of the footprint fp (tt::Footprint's 6 doubles)
//   trilinear_at_lod_read_avx2 TrilinearFilter::at_lod
//   trilinear_sum_along_avx2  TrilinearFilter::sum_along, into sum[0..3]
TexelBits bilinear_read_avx2(const FastRead& r, const double* uv);
TexelBits trilinear_read_avx2(const FastRead& r, const double* fp);
TexelBits trilinear_at_lod_read_avx2(const FastRead& r, const double* uv, double lod);
void trilinear_sum_along_avx2(const FastRead& r, const double* uv, const double* axis, int n, double lod, double* sum);

}  // namespace tt::simd
