// Heatmaps: the colormap's published anchors and lightness order, the picture's layout, and the font.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"
#include "texture/core/color_space.h"
#include "texture/core/error.h"
#include "cli/heatmap.h"

namespace tt {
namespace {

std::array<int, 3> bytes_of(std::array<float, 3> srgb) {
  return {int(std::lround(srgb[0] * 255.0f)), int(std::lround(srgb[1] * 255.0f)), int(std::lround(srgb[2] * 255.0f))};
}

TEST(Heatmap, ViridisHitsItsPublishedSamples) {
  EXPECT_EQ(bytes_of(viridis_srgb(0.0f)), (std::array<int, 3>{68, 1, 84}));
  EXPECT_EQ(bytes_of(viridis_srgb(0.5f)), (std::array<int, 3>{33, 144, 141}));
  EXPECT_EQ(bytes_of(viridis_srgb(1.0f)), (std::array<int, 3>{253, 231, 37}));
  EXPECT_EQ(bytes_of(viridis_srgb(-3.0f)), bytes_of(viridis_srgb(0.0f)));  // clamped
  EXPECT_EQ(bytes_of(viridis_srgb(NAN)), bytes_of(viridis_srgb(0.0f)));
  EXPECT_EQ(bytes_of(viridis_srgb(9.0f)), bytes_of(viridis_srgb(1.0f)));
  // Half way between the samples at 7/8 (170, 220, 50) and 1 (253, 231, 37).
  const std::array<float, 3> mid = viridis_srgb(15.0f / 16.0f);
  EXPECT_NEAR(mid[0] * 255.0f, 211.5f, 1e-3f);
  EXPECT_NEAR(mid[2] * 255.0f, 43.5f, 1e-3f);
}

TEST(Heatmap, ViridisLightnessRisesMonotonically) {
  // "Perceptually ordered": relative luminance of the decoded colour increases all along the map.
  double previous = -1.0;
  for (int i = 0; i <= 256; ++i) {
    const std::array<float, 3> c = viridis_srgb(float(i) / 256.0f);
    const double y = 0.2126 * srgb_to_linear(c[0]) + 0.7152 * srgb_to_linear(c[1]) + 0.0722 * srgb_to_linear(c[2]);
    EXPECT_GT(y, previous) << "sample " << i;
    previous = y;
  }
}

TEST(Heatmap, LabelsUseThreeSignificantDigits) {
  EXPECT_EQ(heatmap_label(0.0123456), "0.0123");
  EXPECT_EQ(heatmap_label(1.5e-5), "1.5E-05");
  EXPECT_EQ(heatmap_label(2.0), "2");
}

TEST(Heatmap, TextUsesTheBuiltInGlyphs) {
  OutputImage img = make_output_image(20, 12, {"R", "G", "B"});
  draw_text(img, 1, 1, "1", 2, {1.0f, 1.0f, 1.0f});
  // "1" is rows 010 / 110 / 010 / 010 / 111: 8 set cells, each 2 x 2 pixels at scale 2.
  int lit = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 20; ++x) lit += img.pixel(x, y)[0] == 1.0f;
  EXPECT_EQ(lit, 32);
  EXPECT_EQ(img.pixel(3, 1)[0], 1.0f);  // top row, middle column
  EXPECT_EQ(img.pixel(1, 1)[0], 0.0f);  // top row, left column is empty
  EXPECT_EQ(img.pixel(1, 9)[0], 1.0f);  // bottom row is full
  // Characters outside the font draw nothing; text past the border is clipped, not an error.
  OutputImage blank = make_output_image(8, 8, {"R", "G", "B"});
  draw_text(blank, 0, 0, "x?", 1, {1.0f, 1.0f, 1.0f});
  draw_text(blank, 6, 6, "8", 3, {0.5f, 0.5f, 0.5f});
  EXPECT_EQ(blank.pixel(0, 0)[0], 0.0f);
  EXPECT_EQ(blank.pixel(7, 7)[0], 0.5f);
}

TEST(Heatmap, PictureShowsTheMapAndAScaleBarFromZeroToMax) {
  const int w = 30, h = 40;
  std::vector<float> values(size_t(w) * size_t(h), 0.0f);
  values[size_t(3) * w + 4] = 0.2f;    // the maximum
  values[size_t(10) * w + 20] = 0.1f;  // half of it
  const OutputImage img = render_heatmap(values, w, h, 0.2);
  const HeatmapLayout l = heatmap_layout(w, h, heatmap_label(0.2));
  ASSERT_EQ(img.width, l.width);
  ASSERT_EQ(img.height, l.height);
  EXPECT_GT(l.label_x, w);
  // Written as PNG, the colormap's own bytes come back (sRGB decode then encode is exact to a byte).
  const std::string path = test::scratch_dir() + "/heatmap_picture.png";
  write_image(path, img);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  std::vector<uint8_t> px(size_t(l.width) * size_t(l.height) * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  auto at = [&](int x, int y) {
    const uint8_t* p = &px[(size_t(y) * size_t(l.width) + size_t(x)) * 3];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(at(4, 3), (std::array<int, 3>{253, 231, 37}));
  EXPECT_EQ(at(20, 10), (std::array<int, 3>{33, 144, 141}));
  EXPECT_EQ(at(0, 0), (std::array<int, 3>{68, 1, 84}));
  EXPECT_EQ(at(l.bar_x + 1, l.bar_y), (std::array<int, 3>{253, 231, 37}));
  EXPECT_EQ(at(l.bar_x + 1, l.bar_y + l.bar_height - 1), (std::array<int, 3>{68, 1, 84}));
  // The "0" at the bottom label: its top-left cell is lit (glyph row 111).
  EXPECT_EQ(at(l.label_x, l.bar_y + l.bar_height - 10), (std::array<int, 3>{255, 255, 255}));
}

TEST(Heatmap, TinyMapsStillGetARoomyScaleBar) {
  const OutputImage img = render_heatmap({0.0f, 1.0f}, 2, 1, 1.0);
  const HeatmapLayout l = heatmap_layout(2, 1, "1");
  EXPECT_EQ(img.height, l.height);
  EXPECT_GE(l.bar_height, 2 * 10);  // room for both 10-pixel-high labels
  EXPECT_THROW(render_heatmap({0.0f}, 2, 1, 1.0), Error);
}

}  // namespace
}  // namespace tt
