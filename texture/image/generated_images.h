#pragma once
// Test images made from formulas, so scenes need no committed binaries. Every texel is linear float RGBA
// (alpha 1) and depends only on the arguments: the same call gives the same bits everywhere.
// Texel (i, j) covers uv [i / N, (i + 1) / N] x [j / N, (j + 1) / N] of an N x N image; row j = 0 is v = 0.
#include <numbers>

#include <glm/vec3.hpp>

#include "texture/image/image.h"

namespace tt {

// The checkerboard (texture/image/checkerboard.h) with `checks` squares per uv unit, each texel the exact
// mean of the checkerboard over the texel's square: edges that fall inside a texel are area-weighted
// instead of aliased. With N a multiple of `checks` every texel is pure a or b.
Image make_checker_image(int resolution, int checks, glm::dvec3 a, glm::dvec3 b);

// A zone plate: grey level 1/2 + 1/2 cos(k r^2), r the distance in texels from the image centre, with
// k = pi / N. The local frequency is grad(k r^2) / 2 pi = (x, y) / N cycles per texel, so along each axis
// it rises linearly from 0 at the centre to exactly the Nyquist limit 1/2 at the border: the image
// holds every frequency a texel grid can carry and none it cannot, which makes aliasing by a filter (not
// by the image) visible as false rings.
inline constexpr double kZonePlateKN = std::numbers::pi;  // k * N
Image make_zone_plate_image(int resolution);

// A uv grid: a colour ramp (red = u, green = v, blue = 1/4 at each texel's centre) crossed by one-texel
// white lines at every u = k / lines and v = k / lines; the line for k lies in the texel that holds
// u = k / lines at or right of its left edge, so each period has exactly one line column and one row.
Image make_uv_grid_image(int resolution, int lines);

}  // namespace tt
