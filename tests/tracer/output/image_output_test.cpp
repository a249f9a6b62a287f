// Output image files: EXR round trips, PNG encoding, NaN guard, no half-written files, path checks.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"
#include "texture/core/error.h"
#include "tracer/output/image_output.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  fs::path d = fs::path(test::scratch_dir()) / ("image_output_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Values spanning what a renderer emits: negative, tiny, huge, exact and inexact binary fractions.
OutputImage random_aovs(int w, int h) {
  OutputImage img = make_output_image(w, h, {"R", "G", "B", "A", "uv.u", "uv.v", "J.dudx", "depth", "N.z"});
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_int_distribution<int> e(-30, 30);
  for (float& v : img.data) v = std::ldexp(u(rng), e(rng));
  return img;
}

// The raw 8-bit values of a PNG, read without any decoding.
std::vector<uint8_t> png_bytes(const std::string& path, int* channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the stored bytes, not OIIO's premultiplied view
  auto in = OIIO::ImageInput::open(path, &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  *channels = in->spec().nchannels;
  std::vector<uint8_t> bytes(in->spec().image_pixels() * size_t(*channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, *channels, OIIO::TypeDesc::UINT8, bytes.data()));
  return bytes;
}

TEST(ImageOutput, PixelAddressingIsRowMajorInterleaved) {
  OutputImage img = make_output_image(3, 2, {"R", "G"});
  img.pixel(2, 1)[1] = 5.0f;
  EXPECT_EQ(img.data[(1 * 3 + 2) * 2 + 1], 5.0f);
  EXPECT_EQ(img.channel("G"), 1);
  EXPECT_EQ(img.channel("A"), -1);
}

TEST(ImageOutput, ExrRoundTripIsBitExactWithNamesAndOrder) {
  const std::string dir = fresh_dir("exr_roundtrip");
  const OutputImage img = random_aovs(13, 7);
  write_image(dir + "/a.exr", img);
  const OutputImage back = read_image(dir + "/a.exr");
  ASSERT_EQ(back.width, 13);
  ASSERT_EQ(back.height, 7);
  EXPECT_EQ(back.channels, img.channels);  // order as written, not the file's alphabetical order
  ASSERT_EQ(back.data.size(), img.data.size());
  // float32 channels with lossless compression: the very same bits, so compare with memcmp.
  EXPECT_EQ(std::memcmp(back.data.data(), img.data.data(), img.data.size() * sizeof(float)), 0);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"a.exr"});  // no temporary left behind
}

TEST(ImageOutput, HalfChannelsHoldTheNearestHalf) {
  const std::string dir = fresh_dir("exr_half");
  const OutputImage img = random_aovs(5, 4);
  ImageWriteOptions opt;
  opt.half_channels = {"R", "uv.u"};
  write_image(dir + "/h.exr", img, opt);
  const OutputImage back = read_image(dir + "/h.exr");
  ASSERT_EQ(back.channels, img.channels);
  for (size_t i = 0; i < img.data.size(); ++i) {
    const size_t c = i % img.channels.size();
    const float v = img.data[i];
    // Half channels: exactly the round-to-nearest half of the value (Imath's conversion is that rounding).
    const float expected = (c == 0 || c == 4) ? float(Imath::half(v)) : v;
    EXPECT_EQ(back.data[i], expected) << "channel " << img.channels[c];
  }
}

TEST(ImageOutput, ExrWithoutRecordedOrderPutsColourFirst) {
  const std::string dir = fresh_dir("exr_order");
  const std::string path = dir + "/foreign.exr";
  float z = 3.0f, r = 1.0f, g = 2.0f, b = 4.0f;
  {
    Imf::Header header(1, 1);
    Imf::FrameBuffer fb;
    for (auto [name, p] : {std::pair{"Z", &z}, {"B", &b}, {"R", &r}, {"G", &g}}) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      fb.insert(name, Imf::Slice(Imf::FLOAT, (char*)p, sizeof(float), sizeof(float)));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(1);
  }
  const OutputImage back = read_image(path);
  EXPECT_EQ(back.channels, (std::vector<std::string>{"R", "G", "B", "Z"}));
  EXPECT_EQ(back.data, (ImageValues{1.0f, 2.0f, 4.0f, 3.0f}));
}

TEST(ImageOutput, PngEncodesSrgbWithRounding) {
  const std::string dir = fresh_dir("png_encode");
  // Expected bytes from the IEC 61966-2-1 curve by hand, round(255 * encode(x)):
  //   0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 -> 188
  //   0.2 -> 0.484516 -> 123.55 -> 124;   0.001 (linear toe) -> 12.92 * 0.001 = 0.01292 -> 3.29 -> 3
  //   0 -> 0, 1 -> 255, out-of-range values clamp: -0.3 -> 0, 7 -> 255.
  OutputImage img = make_output_image(7, 1, {"R", "G", "B", "depth"});
  const float values[7] = {0.5f, 0.2f, 0.001f, 0.0f, 1.0f, -0.3f, 7.0f};
  for (int x = 0; x < 7; ++x) {
    img.pixel(x, 0)[0] = img.pixel(x, 0)[1] = img.pixel(x, 0)[2] = values[x];
    img.pixel(x, 0)[3] = 100.0f;  // depth is not written to PNG
  }
  write_image(dir + "/e.png", img);
  int nc = 0;
  std::vector<uint8_t> bytes = png_bytes(dir + "/e.png", &nc);
  ASSERT_EQ(nc, 3);
  const uint8_t expected[7] = {188, 124, 3, 0, 255, 0, 255};
  for (int x = 0; x < 7; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bytes[size_t(x) * 3 + c], expected[x]) << "x " << x;
}

TEST(ImageOutput, PngStoresStraightColourAndLinearAlpha) {
  const std::string dir = fresh_dir("png_alpha");
  OutputImage img = make_output_image(2, 1, {"R", "G", "B", "A"});
  // Premultiplied 0.25 at alpha 0.5 is straight 0.5 -> 188; alpha 0.5 -> 127.5 + 0.5 -> 128.
  float* p = img.pixel(0, 0);
  p[0] = p[1] = p[2] = 0.25f;
  p[3] = 0.5f;
  // Alpha 0 has no colour to recover: stored as is (0) with alpha byte 0.
  write_image(dir + "/a.png", img);
  int nc = 0;
  std::vector<uint8_t> bytes = png_bytes(dir + "/a.png", &nc);
  ASSERT_EQ(nc, 4);
  EXPECT_EQ(bytes[0], 188);
  EXPECT_EQ(bytes[2], 188);
  EXPECT_EQ(bytes[3], 128);
  EXPECT_EQ(bytes[4], 0);
  EXPECT_EQ(bytes[7], 0);
}

TEST(ImageOutput, PngReadsBackLinearWithinQuantisation) {
  const std::string dir = fresh_dir("png_roundtrip");
  OutputImage img = make_output_image(16, 16, {"R", "G", "B"});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : img.data) v = u(rng);
  write_image(dir + "/r.png", img);
  const OutputImage back = read_image(dir + "/r.png");
  ASSERT_EQ(back.channels, img.channels);
  // Rounding to 8 bits moves the encoded value by at most 1/510; the decode curve's slope is at most
  // 2.4/1.055 * 1^1.4 = 2.275 (at 1), so the linear error is at most 2.275/510 = 0.00446.
  for (size_t i = 0; i < img.data.size(); ++i) EXPECT_NEAR(back.data[i], img.data[i], 0.00446f);
}

TEST(ImageOutput, JpegAndGreyFilesReadBackAsLinearRgb) {
  const std::string dir = fresh_dir("jpeg_grey");
  auto write8 = [](const std::string& path, int nc, uint8_t value) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    std::vector<uint8_t> px(16 * 16 * size_t(nc), value);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(16, 16, nc, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
  };
  write8(dir + "/c.jpg", 3, 188);
  write8(dir + "/g.png", 1, 188);
  // sRGB 188 is ((188/255 + 0.055) / 1.055)^2.4 = 0.502886 linear.
  const OutputImage grey = read_image(dir + "/g.png");
  EXPECT_EQ(grey.channels, (std::vector<std::string>{"R", "G", "B"}));  // grey expands to colour
  for (float v : grey.data) EXPECT_NEAR(v, 0.502886f, 1e-6f);
  // A flat JPEG block is coded by its DC term alone; allow one code value of rounding, which the
  // decode slope (1.52 per unit at 188) turns into 1.52 / 255 = 0.006.
  const OutputImage jpeg = read_image(dir + "/c.jpg");
  ASSERT_EQ(jpeg.channels.size(), 3u);
  for (float v : jpeg.data) EXPECT_NEAR(v, 0.502886f, 0.006f);
}

TEST(ImageOutput, NonFiniteValuesAreWrittenAsZeroWithAWarning) {
  const std::string dir = fresh_dir("nonfinite");
  OutputImage img = make_output_image(2, 2, {"R", "G", "B"}, 0.5f);
  img.pixel(0, 0)[1] = std::nanf("");
  img.pixel(1, 1)[2] = INFINITY;
  img.pixel(1, 0)[0] = -INFINITY;
  testing::internal::CaptureStderr();
  write_image(dir + "/n.exr", img);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("3 non-finite values"), std::string::npos) << err;
  EXPECT_NE(err.find("n.exr"), std::string::npos) << err;
  const OutputImage back = read_image(dir + "/n.exr");
  EXPECT_EQ(back.pixel(0, 0)[1], 0.0f);
  EXPECT_EQ(back.pixel(1, 1)[2], 0.0f);
  EXPECT_EQ(back.pixel(1, 0)[0], 0.0f);
  EXPECT_EQ(back.pixel(1, 0)[1], 0.5f);
}

TEST(ImageOutput, FinishedWriteLeavesOnlyTheFinalFileAndReplacesAnOldOne) {
  const std::string dir = fresh_dir("replace");
  write_image(dir + "/x.exr", make_output_image(2, 2, {"R"}, 1.0f));
  write_image(dir + "/x.exr", make_output_image(3, 1, {"R"}, 2.0f));
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"x.exr"});
  const OutputImage back = read_image(dir + "/x.exr");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.data[0], 2.0f);
}

TEST(ImageOutput, FailedWriteLeavesNothingAndKeepsTheOldFile) {
  const std::string dir = fresh_dir("failed");
  const std::string path = dir + "/keep.png";
  write_image(path, make_output_image(1, 1, {"R", "G", "B"}, 1.0f));
  const auto before = fs::file_size(path);
  // The PNG writer rejects an image without colour after it has chosen its temporary name: nothing may
  // be left behind, and the old file under the final name must survive untouched.
  EXPECT_THROW(write_image(path, make_output_image(1, 1, {"depth"})), Error);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"keep.png"});
  EXPECT_EQ(fs::file_size(path), before);
  EXPECT_EQ(read_image(path).data[0], 1.0f);  // 255 decodes to exactly 1
}

TEST(ImageOutput, WriteIntoAFileInsteadOfAFolderFailsNamingThePath) {
  // A parent that is a regular file fails even for root, unlike a read-only folder.
  const std::string dir = fresh_dir("parent_file");
  { std::ofstream(dir + "/plain") << "x"; }
  const std::string path = dir + "/plain/out.exr";
  try {
    write_image(path, make_output_image(1, 1, {"R"}));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"plain"});
}

TEST(ImageOutput, WriteRejectsBadImagesAndExtensions) {
  const std::string dir = fresh_dir("bad");
  EXPECT_THROW(write_image(dir + "/a.tif", make_output_image(1, 1, {"R"})), Error);
  EXPECT_THROW(write_image(dir + "/a.exr", make_output_image(0, 1, {"R"})), Error);
  EXPECT_THROW(write_image(dir + "/a.exr", make_output_image(1, 1, {"R", "R"})), Error);
  OutputImage short_data = make_output_image(2, 2, {"R"});
  short_data.data.pop_back();
  EXPECT_THROW(write_image(dir + "/a.exr", short_data), Error);
  ImageWriteOptions opt;
  opt.half_channels = {"Q"};
  EXPECT_THROW(write_image(dir + "/a.exr", make_output_image(1, 1, {"R"}), opt), Error);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(ImageOutput, CheckOutputPath) {
  const std::string dir = fresh_dir("check");
  EXPECT_NO_THROW(check_output_path(dir + "/ok.exr"));
  EXPECT_NO_THROW(check_output_path(dir + "/ok.PNG"));
  try {
    check_output_path(dir + "/bad.jpg");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jpg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".exr or .png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_output_path(dir + "/new/deeper/x.exr", false), Error);
  EXPECT_FALSE(fs::exists(dir + "/new"));
  EXPECT_NO_THROW(check_output_path(dir + "/new/deeper/x.exr", true));
  EXPECT_TRUE(fs::is_directory(dir + "/new/deeper"));
  EXPECT_FALSE(fs::exists(dir + "/new/deeper/x.exr"));   // checking creates no file
  EXPECT_THROW(check_output_path(dir + "/new"), Error);  // no extension
  fs::create_directories(dir + "/folder.exr");
  EXPECT_THROW(check_output_path(dir + "/folder.exr"), Error);
  { std::ofstream(dir + "/plain") << "x"; }
  EXPECT_THROW(check_output_path(dir + "/plain/x.exr"), Error);
  EXPECT_THROW(check_output_path(dir + "/plain/sub/x.exr", true), Error);
}

TEST(ImageOutput, ReadMissingFileNamesIt) {
  const std::string path = fresh_dir("missing") + "/nothing.exr";
  try {
    read_image(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ImageOutput, ReadCorruptExrIsAnError) {
  const std::string path = fresh_dir("corrupt") + "/junk.exr";
  { std::ofstream(path) << "not an exr file at all"; }
  EXPECT_THROW(read_image(path), Error);
}

}  // namespace
}  // namespace tt
