#pragma once
// The summed-area table (Crow 1984) of a texture, per channel, with sums in a type that keeps them exact.
//
// Storage. Texels are float32 linear light. An 8-bit sRGB file is decoded on load, so a table over its
// 8-bit *encoded* values would average the wrong (non-linear) quantity and cannot be used; what matters is
// whether the linear values themselves lie on an integer grid. The table looks at the values:
//   Sum32   every value is k / 255 (an 8-bit *linear* source, or generated data on that grid) and
//           255 * W * H < 2^32 (true up to 4096 x 4096 = 16 777 216 texels; the bound is 16 843 009):
//           integers k summed in uint32. Every entry, and so every box sum, is below 2^32: exact.
//   Sum64   every value is k / 65535 (16-bit linear sources, and 8-bit ones beyond the Sum32 bound, as
//           k / 255 = 257 k / 65535): integers in uint64, exact while 65535 * W * H < 2^64 (any texture
//           that fits in memory).
//   Double  anything else (sRGB-decoded 8/16-bit, half, float): double sums of (v - mean), the mean
//           subtracted per channel first (Hensley et al. 2005) so entries stay near 0 instead of growing to
//           W * H * mean; the relative error of a box is then ~1e-16 * (W * H) / (box area) * (spread /
//           box mean), far below float32 texel precision. Not exact, and stated so.
//   Float32 a plain float sum of the raw values: for the test that shows why it is not used (a one-texel
//           box at the far corner of a 1024^2 texture loses ~4 decimal digits).
// A value on the grid is recognised when |v - k / s| <= 1e-6 (float32 k / 255 and k / 65535 are within
// 4e-8 of the grid; random floats land that close to every one of 4 W H values with probability ~0).
//
// Lookup. box_mean(x1, x2, y1, y2, wrap) is the exact mean of the piecewise-constant texture (texel (i, j)
// covering [i, i+1) x [j, j+1)) over the rectangle, for any rectangle: fractional edges, crossing the edge,
// larger than the texture, under every wrap mode (texture/prefilter/sat_axis.h). Each axis's functional is rewritten
// by summation by parts as a few disjoint integer intervals with real weights; each interval pair is one
// integer box sum S(b,d) - S(a,d) - S(b,c) + S(a,c), exact in the integer types, then weighted in double.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec4.hpp>

#include "texture/image/image.h"
#include "texture/core/wrap.h"

namespace tt {

enum class SatStorage { Sum32, Sum64, Double, Float32 };

// (w + 1) x (h + 1) nodes, four channels each; node (0, j) and (i, 0) are 0.
template <class T>
struct PrefixTable {
  int w = 0, h = 0;
  std::vector<T> data;
  const T* node(int i, int j) const {  // the lookups' read (counted); node() below is the build's
    const T* p = &data[(size_t(j) * size_t(w + 1) + size_t(i)) * 4];
    note_read(p, 4 * sizeof(T));
    return p;
  }
  T* node(int i, int j) { return &data[(size_t(j) * size_t(w + 1) + size_t(i)) * 4]; }
};

class SummedAreaTable {
 public:
  // Builds with the storage `choose_storage` picks.
  explicit SummedAreaTable(const Image& img);
  SummedAreaTable(const Image& img, SatStorage storage);

  // The storage the table would use for this image's values (see above).
  static SatStorage choose_storage(const Image& img);

  // Mean over [x1, x2] x [y1, y2] in texel units (x1 <= x2, y1 <= y2, finite, non-empty). Adds the
  // table nodes read to *nodes when given.
  glm::dvec4 box_mean(double x1, double x2, double y1, double y2, WrapMode wrap, long long* nodes = nullptr) const;

  SatStorage storage() const { return storage_; }
  int width() const { return w_; }
  int height() const { return h_; }
  size_t entries() const { return size_t(w_ + 1) * size_t(h_ + 1); }
  size_t bytes() const;
  std::string element() const;  // e.g. "uint32 x 4"

  // The raw table, for the batched kernels (texture/batch/batch_lookup.cpp): entries() nodes of 4 channels of
  // the storage's type (uint32, uint64, double, float), node (i, j) at j * (width() + 1) + i, and
  // texel value = node difference / scale() (+ offset() for Double).
  const void* nodes() const;
  double scale() const { return scale_; }
  const glm::dvec4& offset() const { return offset_; }

 private:
  int w_, h_;
  SatStorage storage_;
  double scale_ = 1.0;      // texel value = stored integer / scale_ (+ offset_)
  glm::dvec4 offset_{0.0};  // the mean subtracted before summing (Double)
  std::variant<PrefixTable<uint32_t>, PrefixTable<uint64_t>, PrefixTable<double>, PrefixTable<float>> table_;
};

}  // namespace tt
