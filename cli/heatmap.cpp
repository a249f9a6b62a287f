#include "cli/heatmap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "texture/core/color_space.h"
#include "texture/core/error.h"

namespace tt {

namespace {

// viridis at t = i/8, i = 0..8, as 8-bit sRGB (the published nine-colour palette).
constexpr unsigned char kViridis[9][3] = {{68, 1, 84},    {71, 44, 122}, {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                          {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}};

// 3x5 glyphs, one row per entry, bit 2 = left column.
struct Glyph {
  char c;
  unsigned char rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'E', {7, 4, 7, 4, 7}},
};

constexpr int kTextScale = 2;
constexpr int kGap = 6, kBarWidth = 12, kLabelGap = 4, kMargin = 4;
constexpr int kGlyphHeight = 5 * kTextScale;

std::array<float, 3> linear(std::array<float, 3> srgb) {
  return {srgb_to_linear(srgb[0]), srgb_to_linear(srgb[1]), srgb_to_linear(srgb[2])};
}

void put(OutputImage& img, int x, int y, std::array<float, 3> rgb) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::copy(rgb.begin(), rgb.end(), img.pixel(x, y));
}

}  // namespace

std::array<float, 3> viridis_srgb(float t) {
  const float s = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 8.0f;
  const int i = std::min(int(s), 7);
  const float f = s - float(i);
  std::array<float, 3> c;
  for (int k = 0; k < 3; ++k)
    c[size_t(k)] = (float(kViridis[i][k]) * (1.0f - f) + float(kViridis[i + 1][k]) * f) / 255.0f;
  return c;
}

std::string heatmap_label(double max_value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", max_value);
  std::string s = buf;
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

HeatmapLayout heatmap_layout(int map_width, int map_height, const std::string& max_label) {
  HeatmapLayout l;
  l.map_width = map_width;
  l.map_height = map_height;
  // Tall enough for both labels with room between them, whatever the map's size.
  l.height = std::max(map_height, 2 * kGlyphHeight + 4 * kMargin);
  l.bar_x = map_width + kGap;
  l.bar_y = kMargin;
  l.bar_width = kBarWidth;
  l.bar_height = l.height - 2 * kMargin;
  l.label_x = l.bar_x + kBarWidth + kLabelGap;
  const int chars = int(std::max<size_t>(max_label.size(), 1));
  l.width = l.label_x + chars * 4 * kTextScale + kMargin;
  return l;
}

void draw_text(OutputImage& img, int x, int y, const std::string& text, int scale, std::array<float, 3> rgb) {
  for (size_t n = 0; n < text.size(); ++n) {
    const Glyph* g = std::find_if(std::begin(kFont), std::end(kFont), [&](const Glyph& f) { return f.c == text[n]; });
    if (g == std::end(kFont)) continue;
    const int ox = x + int(n) * 4 * scale;
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col)
        if (g->rows[row] & (4 >> col))
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) put(img, ox + col * scale + dx, y + row * scale + dy, rgb);
  }
}

OutputImage render_heatmap(const std::vector<float>& values, int map_width, int map_height, double max_value) {
  if (map_width <= 0 || map_height <= 0 || values.size() != size_t(map_width) * size_t(map_height))
    throw Error("heatmap: " + std::to_string(values.size()) + " values do not fill a " + std::to_string(map_width) +
                " x " + std::to_string(map_height) + " map");
  const std::string label = heatmap_label(std::max(max_value, 0.0));
  const HeatmapLayout l = heatmap_layout(map_width, map_height, label);
  const float bg = srgb_to_linear(0.12f);
  OutputImage img = make_output_image(l.width, l.height, {"R", "G", "B"}, bg);
  const double inv = max_value > 0.0 ? 1.0 / max_value : 0.0;
  for (int y = 0; y < map_height; ++y)
    for (int x = 0; x < map_width; ++x)
      put(img, x, y, linear(viridis_srgb(float(values[size_t(y) * size_t(map_width) + size_t(x)] * inv))));
  for (int y = 0; y < l.bar_height; ++y) {
    // Top row is the maximum, bottom row 0.
    const float t = l.bar_height > 1 ? 1.0f - float(y) / float(l.bar_height - 1) : 1.0f;
    const std::array<float, 3> c = linear(viridis_srgb(t));
    for (int x = 0; x < l.bar_width; ++x) put(img, l.bar_x + x, l.bar_y + y, c);
  }
  const std::array<float, 3> white = {1.0f, 1.0f, 1.0f};
  draw_text(img, l.label_x, l.bar_y, label, kTextScale, white);
  draw_text(img, l.label_x, l.bar_y + l.bar_height - kGlyphHeight, "0", kTextScale, white);
  return img;
}

}  // namespace tt
