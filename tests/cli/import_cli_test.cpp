// `tracer render model.glb`: a model file renders directly, framed by the automatic camera.
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

const std::string kGlb = "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";

int render(const std::string& args, std::string* err) {
  std::string out;
  return test::run(test::tracer_exe() + " render " + args, &out, err);
}

TEST(ImportCli, GlbRendersFramedWithItsSamplerFilterOrTheOneAsked) {
  const std::string exr = test::scratch_dir() + "/import_box.exr";
  std::filesystem::remove(exr);
  std::string err;
  ASSERT_EQ(render(kGlb + " --res 32x32 --spp 1 --aov none -o " + exr, &err), 0) << err;
  // minFilter NEAREST_MIPMAP_LINEAR names trilinear as the default.
  EXPECT_NE(err.find("filter trilinear"), std::string::npos) << err;
  auto in = OIIO::ImageInput::open(exr);
  ASSERT_TRUE(in) << exr;
  std::vector<float> px(size_t(32 * 32 * in->spec().nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, px.data()));
  const int nc = in->spec().nchannels;
  // The camera frames the bounding sphere: the centre pixel is on the box (lit, > 0) and the corners
  // see the black background (exactly 0: nothing was hit there).
  const float* centre = &px[size_t((16 * 32 + 16) * nc)];
  EXPECT_GT(centre[0] + centre[1] + centre[2], 0.05f);
  for (int corner : {0, 31, 31 * 32, 32 * 32 - 1}) EXPECT_EQ(px[size_t(corner * nc)], 0.0f) << corner;

  ASSERT_EQ(render(kGlb + " --res 16x16 --spp 1 --aov none --filter ewa -o " + exr, &err), 0) << err;
  EXPECT_NE(err.find("filter ewa"), std::string::npos) << err;
}

TEST(ImportCli, BrokenModelIsAClearError) {
  std::string err;
  EXPECT_NE(render("/usr/share/assimp/models/glTF2/MissingBin/BoxTextured.gltf --res 8x8 -o " + test::scratch_dir() +
                       "/x.exr",
                   &err),
            0);
  EXPECT_NE(err.find("MissingBin/BoxTextured.gltf"), std::string::npos) << err;
}

}  // namespace
}  // namespace tt
