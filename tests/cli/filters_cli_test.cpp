// The rip-map and summed-area structures from the outside: `texinfo` lists them with their bytes, and
// `lookup --json` reports the rip-map's [i, j, weight] images and every filter by name.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/png_fixture.h"

namespace tt {
namespace {

// A 16 x 16 8-bit grey ramp written as *linear* (via --color-space linear), made once.
const std::string& ramp16() {
  static const std::string path = [] {
    std::vector<unsigned char> px(16 * 16);
    for (int i = 0; i < 256; ++i) px[size_t(i)] = (unsigned char)i;
    return test::write_png8("ramp16.png", 16, 16, 1, px);
  }();
  return path;
}

std::string tracer(const std::string& args) { return test::tracer_command(args); }

TEST(FiltersCli, TexinfoListsAllFourStructuresWithBytes) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("texinfo " + ramp16() + " --color-space linear --json"), &out, &err), 0) << err;
  const auto s = nlohmann::json::parse(out)["structures"];
  ASSERT_GE(s.size(), 4u);
  EXPECT_EQ(s[0]["bytes"], 256 * 16);
  EXPECT_EQ(s[1]["bytes"], (256 + 64 + 16 + 4 + 1) * 16);
  EXPECT_EQ(s[2]["name"], "rip-map");
  EXPECT_EQ(s[2]["bytes"], 31 * 31 * 16);
  EXPECT_EQ(s[2]["images"].size(), 25u);
  EXPECT_EQ(s[2]["images"][1], nlohmann::json({16, 8}));
  EXPECT_EQ(s[3]["name"], "sat");
  // Linear 8-bit values are on the k / 255 grid: exact uint32 sums, 17 x 17 nodes x 4 channels x 4 bytes.
  EXPECT_EQ(s[3]["element"], "uint32 x 4");
  EXPECT_EQ(s[3]["bytes"], 17 * 17 * 16);
}

TEST(FiltersCli, SrgbDecodedTextureGetsTheDoubleTable) {
  std::string out, err;
  ASSERT_EQ(test::run(tracer("texinfo " + ramp16() + " --json"), &out, &err), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["structures"][3]["element"], "float64 x 4 (mean subtracted)");
}

TEST(FiltersCli, RipmapLookupReportsImagePairs) {
  std::string out, err;
  // Extents 8 x 2 texels of a 16 x 16 texture: image (3, 1) alone.
  ASSERT_EQ(test::run(tracer("lookup " + ramp16() + " --filter ripmap --json"), &out, &err, "0.5 0.5 0.5 0 0 0.125\n"),
            0)
      << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["levels"], nlohmann::json::parse("[[3, 1, 1.0]]"));
}

TEST(FiltersCli, EveryNewFilterIsSelectableByName) {
  for (const char* name : {"aniso", "ewa", "ripmap", "sat", "sat-tent", "reference"}) {
    std::string out, err;
    ASSERT_EQ(test::run(tracer("lookup " + ramp16() + " --filter " + name + " --max-aniso 4"), &out, &err,
                        "0.3 0.6 0.1 0.02 -0.01 0.03\n"),
              0)
        << name << ": " << err;
    EXPECT_FALSE(out.empty()) << name;
  }
}

}  // namespace
}  // namespace tt
