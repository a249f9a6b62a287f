#include "texture/image/generated_images.h"

#include <cmath>

#include "texture/image/checkerboard.h"

namespace tt {

Image make_checker_image(int resolution, int checks, glm::dvec3 a, glm::dvec3 b) {
  const Checkerboard board(checks, a, b);
  const int n = resolution;
  Image img(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 c = board.box_mean({double(i) / n, double(j) / n}, {double(i + 1) / n, double(j + 1) / n});
      img.at(i, j) = Texel(float(c.r), float(c.g), float(c.b), 1.0f);
    }
  return img;
}

Image make_zone_plate_image(int resolution) {
  const int n = resolution;
  const double k = kZonePlateKN / n;
  Image img(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i + 0.5 - 0.5 * n, y = j + 0.5 - 0.5 * n;
      const float g = float(0.5 + 0.5 * std::cos(k * (x * x + y * y)));
      img.at(i, j) = Texel(g, g, g, 1.0f);
    }
  return img;
}

namespace {

// True when texel column [i, i + 1) holds a grid position k * n / lines, tested in integers
// (i * lines <= k * n < (i + 1) * lines) so no rounding can drop or double a line.
bool holds_line(long long i, long long n, long long lines) {
  const long long k = (i * lines + n - 1) / n;  // smallest k with k * n >= i * lines
  return k * n < (i + 1) * lines;
}

}  // namespace

Image make_uv_grid_image(int resolution, int lines) {
  const int n = resolution;
  Image img(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (holds_line(i, n, lines) || holds_line(j, n, lines)) {
        img.at(i, j) = Texel(1.0f);
      } else {
        img.at(i, j) = Texel(float((i + 0.5) / n), float((j + 0.5) / n), 0.25f, 1.0f);
      }
    }
  return img;
}

}  // namespace tt
