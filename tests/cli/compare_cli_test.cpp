// `tracer compare`: exit codes, JSON fields and values, errors for mismatched inputs, the heatmap file.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

// A w x h float RGB EXR whose pixel (x, y) is f(x, y, channel); written with OIIO so this suite does not
// depend on the writer it is testing the reader of.
template <class F>
std::string write_exr(const std::string& name, int w, int h, F f) {
  const std::string path = test::scratch_dir() + "/compare_" + name + ".exr";
  std::vector<float> px(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) px[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] = f(x, y, c);
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out);
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  EXPECT_TRUE(out->open(path, spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
  return path;
}

float pattern(int x, int y, int c) { return float((x * 7 + y * 13 + c * 5) % 32) / 64.0f; }

int compare(const std::string& args, std::string* out, std::string* err) {
  return test::run(test::tracer_exe() + " compare " + args, out, err);
}

nlohmann::json compare_json(const std::string& args) {
  std::string out, err;
  EXPECT_EQ(compare(args + " --json", &out, &err), 0) << err;
  return nlohmann::json::parse(out);
}

TEST(CompareCli, IdenticalImagesGiveZeroErrorNullPsnrAndSsimOne) {
  const std::string a = write_exr("same", 24, 16, pattern);
  const nlohmann::json j = compare_json(a + " " + a);
  EXPECT_EQ(j["rmse"].get<double>(), 0.0);
  EXPECT_TRUE(j["psnr_db"].is_null());  // infinite PSNR
  EXPECT_EQ(j["ssim"].get<double>(), 1.0);
  EXPECT_EQ(j["rel_mse"].get<double>(), 0.0);
  EXPECT_EQ(j["width"].get<int>(), 24);
  EXPECT_EQ(j["height"].get<int>(), 16);
  EXPECT_TRUE(j["crop"].is_null());
  EXPECT_EQ(j["psnr_peak"].get<double>(), 1.0);
  EXPECT_EQ(j["rel_mse_epsilon"].get<double>(), 0.01);
  std::string out, err;
  EXPECT_EQ(compare(a + " " + a, &out, &err), 0) << err;
  EXPECT_NE(out.find("PSNR       inf"), std::string::npos) << out;
}

TEST(CompareCli, OffsetImageReportsKnownMetricsAndTheWorstPixel) {
  const std::string ref = write_exr("ref", 24, 16, pattern);
  // Everything 1/32 brighter, and pixel (17, 9) green 1/4 brighter on top.
  const std::string test = write_exr("off", 24, 16, [](int x, int y, int c) {
    return pattern(x, y, c) + 1.0f / 32.0f + (x == 17 && y == 9 && c == 1 ? 0.25f : 0.0f);
  });
  const nlohmann::json j = compare_json(test + " " + ref);
  // 24*16*3 = 1152 samples: 1151 off by 1/32, one by 9/32. Values are binary fractions, so exact.
  const double mse = (1151.0 / 1024.0 + 81.0 / 1024.0) / 1152.0;
  EXPECT_NEAR(j["rmse"].get<double>(), std::sqrt(mse), 1e-15);
  EXPECT_NEAR(j["psnr_db"].get<double>(), -10.0 * std::log10(mse), 1e-12);
  EXPECT_EQ(j["max_abs_error"]["value"].get<double>(), 9.0 / 32.0);
  EXPECT_EQ(j["max_abs_error"]["x"].get<int>(), 17);
  EXPECT_EQ(j["max_abs_error"]["y"].get<int>(), 9);
  EXPECT_EQ(j["max_abs_error"]["channel"].get<std::string>(), "G");
  EXPECT_LT(j["ssim"].get<double>(), 1.0);
  EXPECT_GT(j["ssim"].get<double>(), 0.9);  // a small uniform shift barely changes structure

  // Cropped to a 6 x 5 region around the worst pixel: it is still reported where it is in the image.
  const nlohmann::json c = compare_json(test + " " + ref + " --crop 14,7,6,5");
  EXPECT_EQ(c["width"].get<int>(), 6);
  EXPECT_EQ(c["crop"]["x"].get<int>(), 14);
  EXPECT_EQ(c["max_abs_error"]["x"].get<int>(), 17);
  EXPECT_EQ(c["max_abs_error"]["y"].get<int>(), 9);
  EXPECT_TRUE(c["ssim"].is_null());  // 6 x 5 is smaller than the 11 x 11 window
  const double crop_mse = (89.0 / 1024.0 + 81.0 / 1024.0) / 90.0;
  EXPECT_NEAR(c["rmse"].get<double>(), std::sqrt(crop_mse), 1e-15);
}

TEST(CompareCli, HeatmapFileIsWritten) {
  const std::string ref = write_exr("hm_ref", 20, 20, pattern);
  const std::string test =
      write_exr("hm_test", 20, 20, [](int x, int y, int c) { return pattern(x, y, c) + (x == 3 ? 0.5f : 0.0f); });
  const std::string heat = test::scratch_dir() + "/heat/out.png";
  fs::remove_all(test::scratch_dir() + "/heat");
  const nlohmann::json j = compare_json(test + " " + ref + " --heatmap " + heat);
  EXPECT_EQ(j["heatmap"].get<std::string>(), heat);
  auto in = OIIO::ImageInput::open(heat);
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_GT(in->spec().width, 20);  // the map plus its scale bar
  // 20 rows would crowd the two 10-pixel labels: the picture is at least 2 * 10 + 4 * 4 (margins) high.
  EXPECT_EQ(in->spec().height, 36);
  std::vector<uint8_t> px(size_t(in->spec().width) * 36 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  // Column 3 holds the maximum error: viridis' yellow end. Column 0 has none: its purple start.
  EXPECT_EQ(px[3 * 3 + 0], 253);
  EXPECT_EQ(px[3 * 3 + 1], 231);
  EXPECT_EQ(px[0], 68);
  EXPECT_EQ(px[1], 1);
}

TEST(CompareCli, MismatchedSizesAreAnError) {
  const std::string a = write_exr("size_a", 8, 8, pattern), b = write_exr("size_b", 8, 9, pattern);
  std::string out, err;
  EXPECT_EQ(compare(a + " " + b, &out, &err), 1);
  EXPECT_NE(err.find("different sizes"), std::string::npos) << err;
  EXPECT_NE(err.find("8 x 9"), std::string::npos) << err;
  EXPECT_NE(err.find(b), std::string::npos) << err;
}

TEST(CompareCli, PngAgainstExrWithTheSameChannelsCompares) {
  const std::string ref = write_exr("png_ref", 12, 12, [](int, int, int) { return 0.5f; });
  const std::string png = test::scratch_dir() + "/compare_grey.png";
  {
    auto out = OIIO::ImageOutput::create(png);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(12, 12, 3, OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> px(12 * 12 * 3, 188);  // sRGB 188 decodes to 0.50289 linear
    ASSERT_TRUE(out->open(png, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
  }
  const nlohmann::json j = compare_json(png + " " + ref);
  // ((188/255 + 0.055) / 1.055)^2.4 = 0.502886; the offset from 0.5 is the RMSE.
  EXPECT_NEAR(j["rmse"].get<double>(), 0.002886, 2e-6);
}

TEST(CompareCli, BadArgumentsFailWithAMessage) {
  const std::string a = write_exr("args", 8, 8, pattern);
  std::string out, err;
  EXPECT_EQ(compare(a + " " + a + " --crop 1,2,3", &out, &err), 1);
  EXPECT_NE(err.find("--crop '1,2,3'"), std::string::npos) << err;
  EXPECT_EQ(compare(a + " " + a + " --crop 4,4,8,8", &out, &err), 1);
  EXPECT_NE(err.find("inside the 8 x 8 image"), std::string::npos) << err;
  EXPECT_EQ(compare(a + " " + test::scratch_dir() + "/missing.exr", &out, &err), 1);
  EXPECT_NE(err.find("missing.exr"), std::string::npos) << err;
  EXPECT_EQ(compare(a + " " + a + " --heatmap " + test::scratch_dir() + "/h.bmp", &out, &err), 1);
  EXPECT_NE(err.find("h.bmp"), std::string::npos) << err;
  EXPECT_EQ(compare(a, &out, &err), 106);  // CLI11: missing positional argument
}

}  // namespace
}  // namespace tt
