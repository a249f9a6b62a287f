#pragma once
// Texel storage: one image level, always four float32 channels (RGBA, linear light), row-major,
// row 0 first. 16 bytes a texel. Grey, grey-alpha and RGB sources are expanded on load (alpha = 1).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "texture/wrap.h"

namespace tt {

using Texel = glm::vec4;
inline constexpr size_t kBytesPerTexel = sizeof(Texel);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Texel> texels;

  Image() = default;
  Image(int w, int h, Texel fill = Texel(0.0f)) : width(w), height(h), texels(size_t(w) * size_t(h), fill) {}

  Texel& at(int x, int y) { return texels[size_t(y) * size_t(width) + size_t(x)]; }
  const Texel& at(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
  size_t texel_count() const { return texels.size(); }
  size_t bytes() const { return texels.size() * kBytesPerTexel; }

  // The texel at integer index (x, y) after wrapping each axis; Black outside reads (0, 0, 0, 0).
  Texel fetch(int64_t x, int64_t y, WrapMode wrap) const {
    int64_t xi = wrap_index(x, width, wrap.u);
    int64_t yi = wrap_index(y, height, wrap.v);
    if (xi < 0 || yi < 0) return Texel(0.0f);
    return texels[size_t(yi) * size_t(width) + size_t(xi)];
  }
};

// Per-channel minimum and maximum over every texel: the range any non-negative-weight filter stays in.
struct TexelRange {
  Texel min{0.0f};
  Texel max{0.0f};
};
TexelRange texel_range(const Image& image);

// Mean of every texel, accumulated in double.
glm::dvec4 texel_mean(const Image& image);

}  // namespace tt
