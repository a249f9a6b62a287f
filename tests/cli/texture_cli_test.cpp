// `tracer texinfo` and `tracer lookup` from the outside: output formats, and errors that name the problem.
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/png_fixture.h"

namespace tt {
namespace {

// A 256 x 256 8-bit RGB checker (16 texel squares) in the scratch folder, made once.
const std::string& checker_png() {
  static const std::string path = [] {
    std::vector<unsigned char> px(256 * 256 * 3);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x)
        for (int c = 0; c < 3; ++c) px[size_t((y * 256 + x) * 3 + c)] = ((x / 16 + y / 16) % 2) ? 255 : 0;
    return test::write_png8("checker.png", 256, 256, 3, px);
  }();
  return path;
}

std::string tracer(const std::string& args) { return test::tracer_command(args); }

TEST(TexinfoCli, JsonListsLevelsAndBytes) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("texinfo " + checker_png() + " --json"), &out, &err), 0) << err;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["width"], 256);
  EXPECT_EQ(j["channels"], 3);
  EXPECT_EQ(j["source_type"], "uint8");
  EXPECT_EQ(j["color_space"], "srgb");
  EXPECT_EQ(j["storage"]["bytes_per_texel"], 16);
  const auto& s = j["structures"];
  ASSERT_GE(s.size(), 2u);
  EXPECT_EQ(s[0]["name"], "base");
  EXPECT_EQ(s[0]["bytes"], 256 * 256 * 16);
  EXPECT_EQ(s[1]["name"], "pyramid");
  EXPECT_EQ(s[1]["images"].size(), 9u);
  EXPECT_EQ(s[1]["images"][8], nlohmann::json({1, 1}));
  // (4^9 - 1) / 3 texels = 87381: the ratio is 4/3 less a quarter texel's worth.
  EXPECT_EQ(s[1]["entries"], 87381);
  EXPECT_NEAR(s[1]["ratio"].get<double>(), 87381.0 / 65536.0, 1e-12);
}

// --texel-format stores pyramid and rip-map levels in 8 (half) or 4 (srgb8) bytes a texel instead of 16:
// their bytes scale exactly by that ratio (same slots, no padding in row-major); the base and the tables
// do not change.
TEST(TexinfoCli, TexelFormatScalesLevelBytesOnly) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("texinfo " + checker_png() + " --json"), &out, &err), 0) << err;
  const auto f32 = nlohmann::json::parse(out);
  for (auto [name, bytes] : {std::pair<std::string, int>{"half", 8}, {"srgb8", 4}}) {
    ASSERT_EQ(test::run(tracer("texinfo " + checker_png() + " --json --texel-format " + name), &out, &err), 0) << err;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["level_storage"]["type"], name);
    EXPECT_EQ(j["level_storage"]["bytes_per_texel"], bytes);
    ASSERT_EQ(j["structures"].size(), f32["structures"].size());
    for (size_t i = 0; i < j["structures"].size(); ++i) {
      const auto &s = j["structures"][i], &r = f32["structures"][i];
      const bool level = s["name"] == "pyramid" || s["name"] == "rip-map";
      EXPECT_EQ(s["bytes"].get<size_t>(),
                level ? r["bytes"].get<size_t>() * size_t(bytes) / 16 : r["bytes"].get<size_t>())
          << name << " " << s["name"];
      if (level) {
        EXPECT_EQ(s["bytes_per_entry"], bytes);
      }
    }
  }
  ASSERT_EQ(test::run(tracer("texinfo " + checker_png() + " --texel-format half"), &out, &err), 0) << err;
  EXPECT_NE(out.find("levels    half RGBA, 8 bytes per texel"), std::string::npos) << out;
}

TEST(TexinfoCli, TextNamesSizeAndLevels) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("texinfo " + checker_png()), &out, &err), 0) << err;
  EXPECT_NE(out.find("256 x 256, 3 channels, uint8, srgb"), std::string::npos) << out;
  EXPECT_NE(out.find("256x256 128x128 64x64 32x32 16x16 8x8 4x4 2x2 1x1"), std::string::npos) << out;
}

TEST(LookupCli, JsonReportsLodLevelsAndTexels) {
  std::string out, err;
  // The seed's example: 256^2 in 40 pixels. Then magnification, then a NaN footprint.
  const std::string in = "0.5 0.5 0.025 0 0 0.025\n# comment\n\n0.03 0.03 0 0 0 0\n0.5 0.5 nan 0 0 inf\n";
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --filter trilinear --json"), &out, &err, in), 0) << err;
  std::istringstream lines(out);
  std::string l1, l2, l3;
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  auto a = nlohmann::json::parse(l1), b = nlohmann::json::parse(l2), c = nlohmann::json::parse(l3);
  EXPECT_NEAR(a["lod"].get<double>(), 2.678071905, 1e-8);
  EXPECT_EQ(a["levels"][1][0], 3);
  EXPECT_NEAR(a["levels"][1][1].get<double>(), 0.678071905, 1e-8);
  EXPECT_EQ(a["texels"], 8);
  EXPECT_EQ(b["lod"], "-inf");
  EXPECT_EQ(b["levels"], nlohmann::json::parse("[[0, 1.0]]"));
  // Texel (0, 0) is black, but (0.03, 0.03) is at texel 7.68: still inside the first black square.
  EXPECT_EQ(b["rgba"][0], 0.0);
  EXPECT_EQ(c["lod"], "inf");
  // The coarsest level of a half-black, half-white checker: linear mean 0.5 (sRGB 255 decodes to 1).
  EXPECT_NEAR(c["rgba"][0].get<double>(), 0.5, 1e-6);
}

TEST(LookupCli, PlainOutputIsFourNumbersPerLine) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --filter point"), &out, &err, "0.07 0.01 0 0 0 0\n"), 0);
  EXPECT_EQ(out, "1 1 1 1\n");  // texel (17, 2): white
}

TEST(LookupCli, WrapModesPerAxis) {
  std::string out, err;
  // u = -0.01 under clamp reads column 0 (black), under repeat column 253 (white square 15 starts at 240).
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --filter point --wrap clamp,repeat"), &out, &err,
                      "-0.01 0.01 0 0 0 0\n"),
            0)
      << err;
  EXPECT_EQ(out, "0 0 0 1\n");
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --filter point --wrap repeat"), &out, &err,
                      "-0.01 0.01 0 0 0 0\n"),
            0)
      << err;
  EXPECT_EQ(out, "1 1 1 1\n");
}

TEST(LookupCli, BadLineNamesTheLineAndField) {
  std::string out, err;
  EXPECT_EQ(test::run(tracer("lookup " + checker_png()), &out, &err, "0 0 0 0 0 0\n0.5 0.5 x 0 0 0\n"), 1);
  EXPECT_NE(err.find("stdin line 2: field 3 is not a number"), std::string::npos) << err;
  EXPECT_EQ(test::run(tracer("lookup " + checker_png()), &out, &err, "0.5 0.5 0\n"), 1);
  EXPECT_NE(err.find("stdin line 1: only 3 numbers"), std::string::npos) << err;
  EXPECT_EQ(test::run(tracer("lookup " + checker_png()), &out, &err, "1 2 3 4 5 6 7\n"), 1);
  EXPECT_NE(err.find("more than six fields"), std::string::npos) << err;
}

TEST(LookupCli, UnknownFilterListsTheValidOnes) {
  std::string out, err;
  EXPECT_EQ(test::run(tracer("lookup " + checker_png() + " --filter gaussian"), &out, &err), 1);
  EXPECT_NE(err.find("unknown filter 'gaussian'"), std::string::npos) << err;
  EXPECT_NE(err.find("trilinear"), std::string::npos) << err;
  EXPECT_EQ(test::run(tracer("lookup " + checker_png() + " --wrap periodic"), &out, &err), 1);
  EXPECT_NE(err.find("unknown wrap mode 'periodic'"), std::string::npos) << err;
}

TEST(LookupCli, MipFilterChangesThePyramid) {
  // At lod 3 (8 texels per pixel) on 16-texel squares, box and lanczos3 pyramids differ near a square's
  // edge; a constant region (a square's centre at level 3) is the same for both.
  std::string box, lanczos, err;
  const std::string in = "0.0625 0.03125 0.03125 0 0 0.03125\n";
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --mip-filter box"), &box, &err, in), 0) << err;
  ASSERT_EQ(test::run(tracer("lookup " + checker_png() + " --mip-filter lanczos3"), &lanczos, &err, in), 0) << err;
  EXPECT_NE(box, lanczos);
  EXPECT_EQ(test::run(tracer("lookup " + checker_png() + " --mip-filter gauss"), &box, &err, in), 1);
  EXPECT_NE(err.find("unknown filter 'gauss' (valid: box, tent, lanczos3, kaiser)"), std::string::npos) << err;
  ASSERT_EQ(test::run(tracer("texinfo --json --mip-filter kaiser " + checker_png()), &box, &err), 0) << err;
  EXPECT_GT(nlohmann::json::parse(box)["structures"][1]["build_ms"].get<double>(), 0.0);
}

TEST(LookupCli, MissingTextureIsOneClearError) {
  std::string out, err;
  const std::string missing = test::scratch_dir() + "/absent.png";
  EXPECT_EQ(test::run(tracer("texinfo " + missing), &out, &err), 1);
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_EQ(test::run(tracer("lookup " + missing), &out, &err, "0 0 0 0 0 0\n"), 1);
  EXPECT_NE(err.find("cannot read texture"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace tt

namespace tt {
namespace {

TEST(FiltersCli, ListsTheWholeCatalogue) {
  std::string out, err;
  ASSERT_EQ(test::run(test::tracer_exe() + " filters --json", &out, &err), 0) << err;
  auto j = nlohmann::json::parse(out);
  std::vector<std::string> names;
  for (const auto& f : j) names.push_back(f["name"]);
  for (const char* expect : {"point", "bilinear", "mip-nearest", "trilinear", "ewa", "oiio-trilinear"})
    EXPECT_NE(std::find(names.begin(), names.end(), expect), names.end()) << expect;
  ASSERT_EQ(test::run(test::tracer_exe() + " filters", &out, &err), 0) << err;
  EXPECT_NE(out.find("lanczos3"), std::string::npos) << out;
}

}  // namespace
}  // namespace tt
