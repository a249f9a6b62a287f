#pragma once
// The footprint: the one type every filter takes.
//
// `uv` is the lookup point, one texture period per unit. Texel (i, j) of a W x H level has its centre at
// ((i + 0.5) / W, (j + 0.5) / H); v = 0 is the first row in memory, which is the top row of the image file.
//
// `dx` and `dy` are the columns of the Jacobian J = [du/dx du/dy; dv/dx dv/dy]: the change of uv for one
// pixel step in x and in y, in uv units. For a box pixel of width 1 the pixel's pre-image is the
// parallelogram uv + s * dx + t * dy, s, t in [-1/2, 1/2].
//
// Degenerate footprints are ordinary input: J zero (magnification), NaN or infinite (grazing or missed
// differentials) and enormous (beyond the coarsest level). Every filter returns a finite colour for them.
#include <cstddef>

#include <glm/vec2.hpp>

namespace tt {

struct Footprint {
  glm::dvec2 uv{0.0};
  glm::dvec2 dx{0.0};  // (du/dx, dv/dx)
  glm::dvec2 dy{0.0};  // (du/dy, dv/dy)
};

// Footprints field by field, for code that holds them as structures of arrays (the renderer's ray
// lanes): item i is {{u[i], v[i]}, {dudx[i], dvdx[i]}, {dudy[i], dvdy[i]}}. A view: it owns nothing.
// Its members are defined out of line (footprint.cpp): this header reaches translation units built with
// AVX, where an inline copy could stand in for the baseline one.
struct FootprintColumns {
  const double* u = nullptr;
  const double* v = nullptr;
  const double* dudx = nullptr;
  const double* dvdx = nullptr;
  const double* dudy = nullptr;
  const double* dvdy = nullptr;

  Footprint operator[](size_t i) const;
  // The view of items offset, offset + 1, ...
  FootprintColumns from(size_t offset) const;
};

}  // namespace tt
