#pragma once
// False-colour pictures of a per-pixel error map, with a scale bar labelled by its range.
//
// The colormap is viridis (van der Walt and Smith, 2015): perceptually ordered, its lightness rises
// monotonically from dark purple (0) through teal to yellow (the maximum), and it stays readable in grey
// and for the common colour-vision deficiencies. It is reproduced here by piecewise-linear interpolation,
// in sRGB, of its nine published samples at t = 0, 1/8, ..., 1.
#include <array>
#include <string>
#include <vector>

#include "tracer/output/image_output.h"

namespace tt {

// The viridis colour at t (clamped to [0, 1]) as sRGB-encoded components in [0, 1].
std::array<float, 3> viridis_srgb(float t);

// Geometry of the picture render_heatmap draws, so tests and callers can find its parts.
struct HeatmapLayout {
  int map_width = 0, map_height = 0;                        // the error map, drawn 1:1 at the top-left corner
  int bar_x = 0, bar_y = 0, bar_width = 0, bar_height = 0;  // the scale bar: max at the top, 0 at the bottom
  int label_x = 0;                                          // left edge of the labels
  int width = 0, height = 0;                                // the whole picture
};
HeatmapLayout heatmap_layout(int map_width, int map_height, const std::string& max_label);

// The text drawn next to the top of the scale bar: the maximum in 3 significant digits ("0.0123", "1.5E-05").
std::string heatmap_label(double max_value);

// Draws `values` (map_width x map_height, row by row from the top) mapped linearly from [0, max_value]
// to the colormap (values above clamp; max_value <= 0 draws everything as 0), with the scale bar and its
// labels "max" at the top and "0" at the bottom, on a dark background. Returns linear R, G, B so
// write_image can store it as PNG (its sRGB encoding gives back the colormap's bytes) or EXR.
OutputImage render_heatmap(const std::vector<float>& values, int map_width, int map_height, double max_value);

// Draws `text` with a built-in 3x5 pixel font (digits, '.', '-', '+', 'E'; other characters are blank)
// magnified `scale` times, top-left corner at (x, y), into R, G, B of `img` with linear colour `rgb`.
// Each character advances 4 * scale pixels. Pixels outside the image are skipped.
void draw_text(OutputImage& img, int x, int y, const std::string& text, int scale, std::array<float, 3> rgb);

}  // namespace tt
