// Pixel windows and EXR data windows: the "x0,y0,x1,y1" form, and write_image/read_image of a window
// of a larger picture with its string attributes (what `render --crop` writes and `merge` reads).
#include <filesystem>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"
#include "texture/core/error.h"
#include "tracer/output/image_output.h"
#include "tracer/output/pixel_window.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

TEST(PixelWindow, ParsesFourIntegersWithExclusiveEnds) {
  const auto w = parse_pixel_window("3,4,10,12");
  ASSERT_TRUE(w);
  EXPECT_EQ(*w, (PixelWindow{3, 4, 10, 12}));
  EXPECT_EQ(w->width(), 7);
  EXPECT_EQ(w->height(), 8);
  EXPECT_EQ(to_string(*w), "3,4,10,12");
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "0,0,0,4", "5,0,4,4", "0,4,4,4", "a,b,c,d", "0;0;4;4", "0,0,4,4x"})
    EXPECT_FALSE(parse_pixel_window(bad)) << bad;
}

TEST(PixelWindow, InsideNeedsANonEmptyWindowWithinTheImage) {
  EXPECT_TRUE(inside({0, 0, 40, 24}, 40, 24));
  EXPECT_TRUE(inside({39, 23, 40, 24}, 40, 24));
  EXPECT_FALSE(inside({0, 0, 41, 24}, 40, 24));
  EXPECT_FALSE(inside({-1, 0, 4, 4}, 40, 24));
  EXPECT_FALSE(inside({4, 4, 4, 8}, 40, 24));
}

// A 5 x 3 window at (7, 2) of a 16 x 8 picture, every value distinct so a misplaced pixel shows.
OutputImage window_image() {
  OutputImage img = make_output_image(5, 3, {"R", "G", "B", "depth"});
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = 0.25f * float(i) - 3.0f;
  return img;
}

ImageWriteOptions window_options() {
  ImageWriteOptions o;
  o.display_width = 16;
  o.display_height = 8;
  o.data_window = {7, 2, 12, 5};
  o.attributes = {{"tracer:spp", "4"}, {"tracer:scene", "0123456789abcdef"}};
  return o;
}

TEST(ExrWindow, RoundTripsTheWindowTheDisplaySizeAndTheAttributes) {
  const std::string path = test::scratch_dir() + "/exr_window.exr";
  const OutputImage img = window_image();
  write_image(path, img, window_options());
  ImageFileInfo info;
  const OutputImage back = read_image(path, &info);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.channels, img.channels);
  EXPECT_EQ(back.data, img.data);  // float32 both ways: exact
  EXPECT_EQ(info.display_width, 16);
  EXPECT_EQ(info.display_height, 8);
  EXPECT_EQ(info.data_window, (PixelWindow{7, 2, 12, 5}));
  auto value = [&](const std::string& name) {
    for (const auto& [n, v] : info.attributes)
      if (n == name) return v;
    return std::string("(missing)");
  };
  EXPECT_EQ(value("tracer:spp"), "4");
  EXPECT_EQ(value("tracer:scene"), "0123456789abcdef");

  // Another reader sees the same placement: OpenEXR's data window inside its display window.
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().x, 7);
  EXPECT_EQ(in->spec().y, 2);
  EXPECT_EQ(in->spec().full_width, 16);
  EXPECT_EQ(in->spec().full_height, 8);
}

TEST(ExrWindow, AWholeImageReadsAsItsOwnWindow) {
  const std::string path = test::scratch_dir() + "/exr_window_whole.exr";
  write_image(path, window_image());
  ImageFileInfo info;
  read_image(path, &info);
  EXPECT_EQ(info.display_width, 5);
  EXPECT_EQ(info.display_height, 3);
  EXPECT_EQ(info.data_window, (PixelWindow{0, 0, 5, 3}));
}

TEST(ExrWindow, RefusesAWindowThatDoesNotFitTheImageOrThePictureAndAPngWindow) {
  const std::string dir = test::scratch_dir() + "/exr_window_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ImageWriteOptions o = window_options();
  o.data_window = {7, 2, 13, 5};  // 6 wide, the image 5
  EXPECT_THROW(write_image(dir + "/a.exr", window_image(), o), Error);
  o.data_window = {12, 2, 17, 5};  // 5 wide, but past the 16-wide picture
  EXPECT_THROW(write_image(dir + "/b.exr", window_image(), o), Error);
  try {
    write_image(dir + "/c.png", window_image(), window_options());
    ADD_FAILURE() << "a PNG window was written";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot record that it is the window 7,2,12,5"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));  // nothing half-written under any name
}

}  // namespace
}  // namespace tt
