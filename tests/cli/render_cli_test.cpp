// `tracer render` end to end: the files it writes, the options it takes and the errors it gives.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

std::string scene(const std::string& name) { return test::source_dir() + "/scenes/" + name; }

int render(const std::string& args, std::string* err) {
  std::string out;
  return test::run(test::tracer_exe() + " render " + args, &out, err);
}

TEST(RenderCli, WritesExrWithAovsAndPngInOneRun) {
  const std::string exr = test::scratch_dir() + "/render_default.exr",
                    png = test::scratch_dir() + "/render_default.png";
  fs::remove(exr);
  fs::remove(png);
  std::string err;
  ASSERT_EQ(render(scene("default.json") + " --res 40x24 --spp 1 --threads 2 -o " + exr + " -o " + png, &err), 0)
      << err;
  // The summary line names rays, the rate and the filter.
  EXPECT_NE(err.find("Mrays/s"), std::string::npos) << err;
  EXPECT_NE(err.find("filter trilinear"), std::string::npos) << err;

  auto in = OIIO::ImageInput::open(exr);
  ASSERT_TRUE(in) << exr;
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 40);
  EXPECT_EQ(spec.height, 24);
  for (const char* c : {"R", "G", "B", "uv.u", "uv.v", "J.dudx", "J.dvdx", "J.dudy", "J.dvdy", "lod", "aniso", "depth",
                        "N.x", "N.y", "N.z"}) {
    EXPECT_GE(spec.channelindex(c), 0) << "missing channel " << c;
  }
  std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  long bad = 0;
  for (float v : px) bad += !std::isfinite(v);
  EXPECT_EQ(bad, 0);
  // The floor fills the bottom row: depth there is positive; the sky in the top row is a miss (depth 0).
  const int depth = spec.channelindex("depth");
  EXPECT_GT(px[(size_t(23) * 40 + 20) * spec.nchannels + depth], 0.0f);
  EXPECT_EQ(px[(size_t(0) * 40 + 0) * spec.nchannels + depth], 0.0f);

  auto pin = OIIO::ImageInput::open(png);
  ASSERT_TRUE(pin) << png;
  EXPECT_EQ(pin->spec().width, 40);
  EXPECT_EQ(pin->spec().nchannels, 3);
}

TEST(RenderCli, AovListSelectsChannels) {
  const std::string exr = test::scratch_dir() + "/render_aov.exr";
  std::string err;
  ASSERT_EQ(render(scene("checker-plane.json") + " --res 16x16 --aov depth,N --filter point -o " + exr, &err), 0)
      << err;
  auto in = OIIO::ImageInput::open(exr);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 3 + 1 + 3);
  EXPECT_LT(in->spec().channelindex("uv.u"), 0);
  EXPECT_GE(in->spec().channelindex("N.y"), 0);
}

TEST(RenderCli, BadOutputPathFailsBeforeRendering) {
  std::string err;
  EXPECT_EQ(render(scene("default.json") + " -o " + test::scratch_dir() + "/x.bmpx", &err), 1);
  EXPECT_NE(err.find("x.bmpx"), std::string::npos) << err;
  EXPECT_EQ(err.find("Mrays/s"), std::string::npos) << "rendered anyway: " << err;
}

TEST(RenderCli, UnknownFilterAndBadResolutionAreErrors) {
  std::string err;
  EXPECT_EQ(render(scene("default.json") + " --filter blurry -o " + test::scratch_dir() + "/f.exr", &err), 1);
  EXPECT_NE(err.find("blurry"), std::string::npos) << err;
  EXPECT_NE(err.find("trilinear"), std::string::npos) << "should list the valid names: " << err;
  EXPECT_EQ(render(scene("default.json") + " --res 64by64 -o " + test::scratch_dir() + "/f.exr", &err), 1);
  EXPECT_NE(err.find("64by64"), std::string::npos) << err;
  EXPECT_EQ(render(scene("default.json") + " --aov uv,normals -o " + test::scratch_dir() + "/f.exr", &err), 1);
  EXPECT_NE(err.find("normals"), std::string::npos) << err;
  EXPECT_EQ(render(scene("default.json") + " --samples centered -o " + test::scratch_dir() + "/f.exr", &err), 1);
  EXPECT_NE(err.find("--samples: unknown placement 'centered' (valid: jittered, centred)"), std::string::npos) << err;
}

TEST(RenderCli, MissingSceneNamesTheFile) {
  std::string err;
  EXPECT_NE(render(test::scratch_dir() + "/no-such-scene.json", &err), 0);
  EXPECT_NE(err.find("no-such-scene.json"), std::string::npos) << err;
}

std::vector<float> exr_pixels(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return {};
  return px;
}

// The scene file's per-texture mip_filter builds the pyramid; --mip-filter overrides it for every texture.
TEST(RenderCli, MipFilterOfTheSceneFileAndItsOverride) {
  const std::string dir = test::scratch_dir();
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(scene("zone-plate.json")));
  for (auto& t : doc["textures"]) t["mip_filter"] = "kaiser";
  const std::string kaiser_scene = dir + "/zone-plate-kaiser.json";
  std::ofstream(kaiser_scene) << doc.dump(2);
  const std::string common = " --res 24x24 --spp 1 --aov none --filter trilinear -o ";
  std::string err;
  ASSERT_EQ(render(scene("zone-plate.json") + common + dir + "/zp-box.exr", &err), 0) << err;
  ASSERT_EQ(render(kaiser_scene + common + dir + "/zp-kaiser.exr --stats " + dir + "/zp-kaiser.json", &err), 0) << err;
  ASSERT_EQ(render(kaiser_scene + common + dir + "/zp-override.exr --mip-filter box", &err), 0) << err;
  const auto box = exr_pixels(dir + "/zp-box.exr"), kaiser = exr_pixels(dir + "/zp-kaiser.exr");
  ASSERT_FALSE(box.empty());
  EXPECT_NE(box, kaiser);                                // the scene file's kaiser pyramid shows
  EXPECT_EQ(box, exr_pixels(dir + "/zp-override.exr"));  // and --mip-filter box undoes it
  const auto stats = nlohmann::json::parse(std::ifstream(dir + "/zp-kaiser.json"));
  EXPECT_EQ(stats["mip_filter"], "scene");
}

// --texel-layout and --texel-format choose the levels' storage for every image texture: tiled gives the
// row-major pixels (tests/tracer/render/texel_storage_render_test.cpp has the bound for half), the stats name
// both, and a bad name fails before the scene is read, listing the valid ones.
TEST(RenderCli, TexelLayoutAndFormatOptions) {
  const std::string dir = test::scratch_dir();
  const std::string common = " --res 24x24 --spp 1 --aov none --filter trilinear -o ";
  std::string err;
  ASSERT_EQ(render(scene("zone-plate.json") + common + dir + "/zp-row.exr", &err), 0) << err;
  ASSERT_EQ(render(scene("zone-plate.json") + common + dir +
                       "/zp-tiled.exr --texel-layout tiled --texel-format half --stats " + dir + "/zp-tiled.json",
                   &err),
            0)
      << err;
  ASSERT_EQ(render(scene("zone-plate.json") + common + dir + "/zp-tiled-float.exr --texel-layout tiled", &err), 0)
      << err;
  const auto row = exr_pixels(dir + "/zp-row.exr");
  ASSERT_FALSE(row.empty());
  EXPECT_EQ(row, exr_pixels(dir + "/zp-tiled-float.exr"));
  EXPECT_NE(row, exr_pixels(dir + "/zp-tiled.exr"));  // half levels round the texels
  const auto stats = nlohmann::json::parse(std::ifstream(dir + "/zp-tiled.json"));
  EXPECT_EQ(stats["texel_layout"], "tiled");
  EXPECT_EQ(stats["texel_format"], "half");
  EXPECT_EQ(render(test::scratch_dir() + "/no-such-scene.json --texel-layout morton -o " + dir + "/f.exr", &err), 1);
  EXPECT_NE(err.find("--texel-layout: unknown layout 'morton' (valid: row, tiled)"), std::string::npos) << err;
  EXPECT_EQ(render(scene("default.json") + " --texel-format fp16 -o " + dir + "/f.exr", &err), 1);
  EXPECT_NE(err.find("--texel-format: unknown format 'fp16' (valid: "), std::string::npos) << err;
}

// A second --reference render with the same inputs reads the cached image instead of rendering it again,
// --no-cache renders anyway; the cached file is the same pixels.
TEST(RenderCli, ReferenceIsCachedAndReused) {
  const std::string dir = test::scratch_dir() + "/refs-cli";
  fs::remove_all(dir);
  const std::string args =
      scene("gltf-box-textured.json") + " --reference --spp 4 --res 16x16 --aov none --ref-cache " + dir;
  std::string err;
  for (const char* run : {"first", "second", "forced"}) {
    const std::string extra = std::string(run) == "forced" ? " --no-cache" : "";
    ASSERT_EQ(render(args + extra + " -o " + dir + "/" + run + ".exr --stats " + dir + "/" + run + ".json", &err), 0)
        << err;
  }
  auto cached = [&](const char* run) {
    return nlohmann::json::parse(std::ifstream(dir + "/" + run + ".json"))["cached"].get<bool>();
  };
  EXPECT_FALSE(cached("first"));
  EXPECT_TRUE(cached("second"));
  EXPECT_FALSE(cached("forced"));
  EXPECT_EQ(exr_pixels(dir + "/first.exr"), exr_pixels(dir + "/second.exr"));
}

}  // namespace
}  // namespace tt
