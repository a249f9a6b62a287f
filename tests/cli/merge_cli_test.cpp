// `tracer render --crop` and `tracer merge`: windows of a render assembled into the full image, and the
// parts merge refuses.
//
// Every comparison here is exact (file bytes, or float bits): a pixel's value depends only on the seed,
// its coordinates and the sample index (sampling.h), so a window is the same arithmetic on the same
// inputs as the full render's pixels, and merging only copies floats. Any difference at all is a bug.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

// A 40x24 film crosses the renderer's 16-pixel tiles, and the windows below cut through tiles, so a
// window whose tiles started anywhere but its own origin would show.
const std::string kScene = "/scenes/default.json";
const std::string kFilm = " --res 40x24 --threads 2";
const std::string kSpp = " --spp 2";  // every render's but the reference's
const char* kQuarters[4] = {"0,0,17,11", "17,0,40,11", "0,11,23,24", "23,11,40,24"};

std::string scratch(const std::string& name) { return test::scratch_dir() + "/merge_" + name; }

int tracer(const std::string& args, std::string* err) {
  std::string out;
  return test::run(test::tracer_exe() + " " + args, &out, err);
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Renders the four quarters of the film with `extra` options into merge_<tag>_<i>.exr.
std::vector<std::string> render_quarters(const std::string& tag, const std::string& extra) {
  std::vector<std::string> parts;
  for (int i = 0; i < 4; ++i) {
    parts.push_back(scratch(tag + "_" + std::to_string(i) + ".exr"));
    std::string err;
    EXPECT_EQ(tracer("render " + test::source_dir() + kScene + kFilm + extra + " --crop " + kQuarters[i] + " -o " +
                         parts.back(),
                     &err),
              0)
        << err;
  }
  return parts;
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += " " + p;
  return s;
}

TEST(MergeCli, FourWindowsMergeIntoTheFullRenderBitForBit) {
  const std::string full = scratch("full.exr"), merged = scratch("merged.exr");
  std::string err;
  ASSERT_EQ(tracer("render " + test::source_dir() + kScene + kFilm + kSpp + " -o " + full, &err), 0) << err;
  const auto parts = render_quarters("q", kSpp);
  ASSERT_EQ(tracer("merge" + join(parts) + " -o " + merged, &err), 0) << err;
  EXPECT_NE(err.find("4 parts -> 40x24"), std::string::npos) << err;
  // The merged file is written like a full render (no window, no identity), so it is the same bytes.
  const std::string a = bytes(full), b = bytes(merged);
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "merged EXR differs from the full render's (" << a.size() << " vs " << b.size() << " bytes)";
}

TEST(MergeCli, APartRecordsItsWindowInsideTheDisplayWindowAndItsRender) {
  const auto parts = render_quarters("hdr", kSpp);
  auto in = OIIO::ImageInput::open(parts[3]);
  ASSERT_TRUE(in) << parts[3];
  const OIIO::ImageSpec& spec = in->spec();
  // Window 23,11,40,24: origin (23, 11), 17 x 13 pixels, inside the 40 x 24 display window.
  EXPECT_EQ(spec.x, 23);
  EXPECT_EQ(spec.y, 11);
  EXPECT_EQ(spec.width, 17);
  EXPECT_EQ(spec.height, 13);
  EXPECT_EQ(spec.full_width, 40);
  EXPECT_EQ(spec.full_height, 24);
  EXPECT_EQ(spec.get_string_attribute("tracer:resolution"), "40x24");
  EXPECT_EQ(spec.get_string_attribute("tracer:spp"), "2");
  EXPECT_EQ(spec.get_string_attribute("tracer:reference"), "0");
  EXPECT_EQ(spec.get_string_attribute("tracer:filter"), "trilinear");
  EXPECT_EQ(spec.get_string_attribute("tracer:footprint"), "differentials");
  EXPECT_EQ(spec.get_string_attribute("tracer:scene").size(), 16u);  // 64-bit FNV-1a in hex
  EXPECT_EQ(std::string(spec.get_string_attribute("tracer:channels")),
            "R,G,B,uv.u,uv.v,J.dudx,J.dvdx,J.dudy,J.dvdy,lod,aniso,depth,N.x,N.y,N.z");
}

TEST(MergeCli, ReferenceCropsMergeIntoTheFullReferenceAndBypassTheCache) {
  const std::string cache = scratch("refcache"), full = scratch("ref_full.exr"), merged = scratch("ref_merged.exr");
  fs::remove_all(cache);
  std::string err;
  ASSERT_EQ(
      tracer("render " + test::source_dir() + kScene + kFilm + " --reference --spp 4 --no-cache -o " + full, &err), 0)
      << err;
  const auto parts = render_quarters("ref", " --reference --spp 4 --ref-cache " + cache);
  EXPECT_FALSE(fs::exists(cache)) << "a crop wrote into the reference cache";
  ASSERT_EQ(tracer("merge" + join(parts) + " -o " + merged, &err), 0) << err;
  EXPECT_TRUE(bytes(full) == bytes(merged));
}

TEST(MergeCli, RefusesAGapNamingTheUncoveredWindowAndTheParts) {
  auto parts = render_quarters("gap", kSpp);
  parts.pop_back();  // 23,11,40,24 missing: 17 x 13 = 221 pixels
  std::string err;
  EXPECT_EQ(tracer("merge" + join(parts) + " -o " + scratch("gap_out.exr"), &err), 1);
  EXPECT_NE(err.find("leave 221 of the 40x24 pixels uncovered, first the window 23,11,40,12"), std::string::npos)
      << err;
  EXPECT_NE(err.find(parts[0] + " (window 0,0,17,11)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(scratch("gap_out.exr")));
}

TEST(MergeCli, RefusesOverlappingWindows) {
  auto parts = render_quarters("ovl", kSpp);
  const std::string wide = scratch("ovl_wide.exr");
  std::string err;
  ASSERT_EQ(tracer("render " + test::source_dir() + kScene + kFilm + kSpp + " --crop 0,0,20,11 -o " + wide, &err), 0)
      << err;
  parts[0] = wide;
  EXPECT_EQ(tracer("merge" + join(parts) + " -o " + scratch("ovl_out.exr"), &err), 1);
  EXPECT_NE(err.find(wide + " (window 0,0,20,11) and " + parts[1] + " (window 17,0,40,11) overlap in 17,0,20,11"),
            std::string::npos)
      << err;
}

TEST(MergeCli, RefusesPartsOfDifferentRenders) {
  auto parts = render_quarters("mix", kSpp);
  struct Case {
    std::string options, field;
  };
  for (const Case& c :
       {Case{" --spp 3", "tracer:spp is '2' in the first and '3' in the second"},
        Case{kSpp + " --seed 9", "tracer:seed is '1' in the first and '9' in the second"},
        Case{kSpp + " --filter ewa", "tracer:filter is 'trilinear' in the first and 'ewa' in the second"},
        Case{kSpp + " --footprint cones", "tracer:footprint is 'differentials' in the first and 'cones'"},
        Case{kSpp + " --reference", "tracer:reference is '0' in the first and '1' in the second"},
        Case{kSpp + " --samples centred", "tracer:samples is 'jittered' in the first and 'centred'"},
        Case{kSpp + " --texel-format half", "tracer:texel_format is 'float32' in the first and 'half'"},
        Case{kSpp + " --aov none", "tracer:channels is 'R,G,B,uv.u"}}) {
    const std::string odd = scratch("mix_odd.exr");
    std::string err;
    ASSERT_EQ(
        tracer("render " + test::source_dir() + kScene + kFilm + c.options + " --crop 23,11,40,24 -o " + odd, &err), 0)
        << err;
    EXPECT_EQ(tracer("merge" + join({parts[0], parts[1], parts[2], odd}) + " -o " + scratch("mix_out.exr"), &err), 1);
    EXPECT_NE(err.find(parts[0] + " (window 0,0,17,11) and " + odd +
                       " (window 23,11,40,24) are not parts of the same render"),
              std::string::npos)
        << c.options << ": " << err;
    EXPECT_NE(err.find(c.field), std::string::npos) << c.options << ": " << err;
  }
  // The same scene with one more byte (default.json reads no files, so it renders from anywhere): only the
  // scene hash differs.
  const std::string copy = scratch("scene_copy.json"), other = scratch("mix_scene.exr");
  { std::ofstream(copy) << bytes(test::source_dir() + kScene) << " "; }
  std::string err;
  ASSERT_EQ(tracer("render " + copy + kFilm + kSpp + " --crop 23,11,40,24 -o " + other, &err), 0) << err;
  EXPECT_EQ(tracer("merge" + join({parts[0], parts[1], parts[2], other}) + " -o " + scratch("mix_out.exr"), &err), 1);
  EXPECT_NE(err.find("are not parts of the same render: tracer:scene is '"), std::string::npos) << err;
}

TEST(MergeCli, RefusesAFileThatIsNotAPart) {
  const std::string full = scratch("notpart.exr");
  std::string err;
  ASSERT_EQ(tracer("render " + test::source_dir() + kScene + kFilm + kSpp + " -o " + full, &err), 0) << err;
  EXPECT_EQ(tracer("merge " + full + " -o " + scratch("notpart_out.exr"), &err), 1);
  EXPECT_NE(err.find(full + ": not a part made by `tracer render --crop`"), std::string::npos) << err;
}

TEST(MergeCli, RefusesAWindowOutsideItsDisplayWindow) {
  // OpenEXR allows a data window anywhere; written here with OIIO, as another program might.
  const std::string path = scratch("outside.exr");
  OIIO::ImageSpec spec(20, 4, 3, OIIO::TypeDesc::FLOAT);
  spec.x = 30;  // 30..49 of a 40-wide picture
  spec.full_width = 40;
  spec.full_height = 24;
  spec.attribute("tracer:scene", "0123456789abcdef");
  spec.attribute("tracer:resolution", "40x24");
  std::vector<float> px(20 * 4 * 3, 0.5f);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
  std::string err;
  EXPECT_EQ(tracer("merge " + path + " -o " + scratch("outside_out.exr"), &err), 1);
  EXPECT_NE(err.find(path + ": data window 30,0,50,4 is not inside its 40x24 display window"), std::string::npos)
      << err;
}

TEST(MergeCli, CropErrorsNameTheWindow) {
  std::string err;
  const std::string base = "render " + test::source_dir() + kScene + kFilm + kSpp;
  EXPECT_EQ(tracer(base + " --crop 0,0,41,24 -o " + scratch("bad.exr"), &err), 1);
  EXPECT_NE(err.find("--crop: window 0,0,41,24 is not inside the 40x24 image"), std::string::npos) << err;
  EXPECT_EQ(tracer(base + " --crop 5,0,5,24 -o " + scratch("bad.exr"), &err), 1);
  EXPECT_NE(err.find("--crop: '5,0,5,24' is not a window"), std::string::npos) << err;
  EXPECT_EQ(tracer(base + " --crop 0,0,8,8 -o " + scratch("bad.png"), &err), 1);
  EXPECT_NE(err.find("--crop writes EXR only"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(scratch("bad.exr")));
}

}  // namespace
}  // namespace tt
