#pragma once
// Bilinear interpolation in a level stored as half or srgb8 (texture/core/texel_format.h): the four texels are
// decoded to linear float32, then interpolated with exactly the arithmetic of sample_bilinear_reduced, so
// the result has the bits float32 storage of the rounded texels would give. Kept out of line: the float32
// path pays only the branch that sends other formats here.
#include <cstdint>

#include "texture/image/image.h"

namespace tt {

// x0, x1 / y0, y1: the wrapped column and row indices of the 2 x 2 neighbourhood (-1: black outside);
// tx, ty: the fractions towards x1, y1. By value, so the float32 caller keeps its indices in registers.
Texel sample_bilinear_packed(const Image& img, int64_t x0, int64_t x1, int64_t y0, int64_t y1, float tx, float ty);

}  // namespace tt
