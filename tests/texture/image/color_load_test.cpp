// Colour decode and image loading: integer files are sRGB and decoded on load, float files are linear,
// both overridable; 1-4 channels expand to RGBA.
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "texture/core/error.h"
#include "texture/prefilter/texture.h"

namespace tt {
namespace {

TEST(ColorSpace, KnownValuesAndRoundTrip) {
  // sRGB 0.5 is linear ((0.5 + 0.055) / 1.055)^2.4 = 0.2140411...
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.21404114f, 1e-6f);
  EXPECT_NEAR(srgb_to_linear(0.04045f), 0.04045f / 12.92f, 1e-8f);  // the linear toe
  EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_NEAR(srgb_to_linear(1.0f), 1.0f, 1e-6f);
  for (int i = 0; i <= 255; ++i) {
    float e = i / 255.0f;
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(e)), e, 2e-6f) << i;
  }
}

std::string write(const std::string& name, int w, int h, int nc, OIIO::TypeDesc type, const std::vector<float>& px) {
  std::string path = test::scratch_dir() + "/" + name;
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out);
  OIIO::ImageSpec spec(w, h, nc, type);
  EXPECT_TRUE(out->open(path, spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
  return path;
}

TEST(Load, EightBitPngIsDecodedFromSrgb) {
  auto path = write("grey.png", 2, 1, 1, OIIO::TypeDesc::UINT8, {128 / 255.0f, 1.0f});
  auto t = load_texture(path);
  EXPECT_EQ(t->info().color_space, ColorSpace::SRGB);
  EXPECT_EQ(t->info().channels, 1);
  EXPECT_EQ(t->info().source_type, "uint8");
  EXPECT_NEAR(t->base().at(0, 0).r, srgb_to_linear(128 / 255.0f), 1e-6f);
  EXPECT_EQ(t->base().at(0, 0).g, t->base().at(0, 0).r);  // grey expands to RGB
  EXPECT_EQ(t->base().at(0, 0).a, 1.0f);
  // Overridden to linear, the stored value is the code value itself.
  auto lin = load_texture(path, ColorSpaceChoice::Linear);
  EXPECT_NEAR(lin->base().at(0, 0).r, 128 / 255.0f, 1e-6f);
}

TEST(Load, SixteenBitTiffIsSrgbByDefault) {
  auto path = write("rgb16.tif", 1, 1, 3, OIIO::TypeDesc::UINT16, {0.5f, 0.25f, 1.0f});
  auto t = load_texture(path);
  EXPECT_EQ(t->info().color_space, ColorSpace::SRGB);
  EXPECT_NEAR(t->base().at(0, 0).r, srgb_to_linear(0.5f), 1e-4f);  // 16-bit quantisation: 1/65535
  EXPECT_NEAR(t->base().at(0, 0).g, srgb_to_linear(0.25f), 1e-4f);
}

TEST(Load, FloatExrIsLinearAndKeepsAlpha) {
  auto path = write("rgba.exr", 2, 1, 4, OIIO::TypeDesc::FLOAT, {0.5f, 2.0f, 0.1f, 0.75f, 0, 0, 0, 0});
  auto t = load_texture(path);
  EXPECT_EQ(t->info().color_space, ColorSpace::Linear);
  EXPECT_EQ(t->base().at(0, 0), Texel(0.5f, 2.0f, 0.1f, 0.75f));
  EXPECT_EQ(t->info().channels, 4);
  auto forced = load_texture(path, ColorSpaceChoice::SRGB);
  EXPECT_NEAR(forced->base().at(0, 0).r, srgb_to_linear(0.5f), 1e-6f);
}

TEST(Load, HalfExrIsLinear) {
  auto path = write("half.exr", 1, 1, 3, OIIO::TypeDesc::HALF, {0.5f, 0.25f, 0.125f});
  auto t = load_texture(path);
  EXPECT_EQ(t->info().source_type, "half");
  EXPECT_EQ(t->base().at(0, 0), Texel(0.5f, 0.25f, 0.125f, 1.0f));  // exactly representable in half
}

TEST(Load, RowZeroIsTheTopOfTheFile) {
  auto path = write("rows.exr", 1, 2, 1, OIIO::TypeDesc::FLOAT, {0.0f, 1.0f});
  auto t = load_texture(path);
  EXPECT_EQ(t->base().at(0, 0).r, 0.0f);
  EXPECT_EQ(t->base().at(0, 1).r, 1.0f);
}

TEST(Load, OversizedTextureIsRefusedBeforeAllocation) {
  // 64 x 64 x 3 half channels needs 64*64*(16 + 2*6) bytes (RGBA floats, the half texels twice) plus a
  // row of 64*3 floats = 115456 bytes (texture.cpp, load_bytes): a budget of 100000 refuses it, that
  // exact figure loads.
  auto path = write("big.exr", 64, 64, 3, OIIO::TypeDesc::HALF, std::vector<float>(64 * 64 * 3, 0.5f));
  try {
    load_texture(path, ColorSpaceChoice::Auto, 100000);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("64 x 64 x 3 channels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(load_texture(path, ColorSpaceChoice::Auto, 115456));
  EXPECT_THROW(load_texture(path, ColorSpaceChoice::Auto, 115455), Error);
}

TEST(Load, TruncatedFileIsAnError) {
  auto good = write("whole.png", 64, 64, 3, OIIO::TypeDesc::UINT8, std::vector<float>(64 * 64 * 3, 0.25f));
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = test::scratch_dir() + "/cut.png";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(load_texture(cut), Error);
}

TEST(Load, MissingAndCorruptFilesNameThePath) {
  const std::string missing = test::scratch_dir() + "/no-such.png";
  try {
    load_texture(missing);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string corrupt = test::scratch_dir() + "/corrupt.png";
  { std::ofstream(corrupt) << "\x89PNG\r\n\x1a\nthis is not a png"; }
  EXPECT_THROW(load_texture(corrupt), Error);
}

}  // namespace
}  // namespace tt
