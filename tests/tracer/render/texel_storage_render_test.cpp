// RenderOptions::texel_layout and texel_format reach every image texture's pyramid and rip-map levels.
// The tiled layout stores the same texels in another order (levels padded to whole 8 x 8 tiles) and
// every filter reads them with the same arithmetic, so the image is the row-major one bit for bit, on both render paths
// (the packet path's batched trilinear and aniso read tiled levels in their SIMD kernels; the clamp-wrapped zone
// plate takes their scalar fallback). Half levels round each level texel to 11 significant bits, |h - f| <= 2^-11 |f|
// for |f| >= 2^-14 (below it, half's subnormals err by up to 2^-25 absolutely); a filtered value is a weighted mean of
// level texels (non-negative weights summing to 1, the same weights in both storages), and the shipped textures' texels
// are all non-negative, so the mean's error is within 2^-11 of the mean; every shipped material scales it by
// non-negative factors (albedo, lights, Fresnel), so a half pixel is within 2^-11 of the float one, relatively, plus
// float summation noise and the subnormals' share (1e-6 of the image's largest value covers both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/support/simd_env.h"
#include "tests/support/test_paths.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

SceneDescription scene(const char* name) {
  return load_scene_file((fs::path(test::source_dir()) / "scenes" / name).string());
}

RenderOptions small_options(const SceneDescription& s) {
  RenderOptions o = options_from_scene(s);
  o.aovs = {};
  o.width = 37;
  o.height = 26;
  o.spp = 2;
  o.threads = 2;
  return o;
}

TEST(TexelStorageRender, TiledLevelsGiveTheRowMajorImage) {
  TT_SKIP_IF_SIMD_ENV_UNSUPPORTED();
  for (const char* name : {"default.json", "gltf-box-textured.json", "zone-plate.json"}) {
    const SceneDescription s = scene(name);
    for (const char* filter : {"trilinear", "aniso", "ewa", "mip-nearest", "ripmap"}) {
      for (bool packets : {true, false}) {
        RenderOptions o = small_options(s);
        o.filter = filter;
        o.packets = packets;
        RenderStats row_stats, tiled_stats;
        const OutputImage row = render(s, o, &row_stats);
        o.filtering.texel_layout = TexelLayout::Tiled;
        const OutputImage tiled = render(s, o, &tiled_stats);
        ASSERT_EQ(row.data.size(), tiled.data.size());
        // Levels narrower than a tile are padded to one, so tiled storage is larger: the option arrived.
        EXPECT_GT(tiled_stats.texture_bytes, row_stats.texture_bytes) << name << " " << filter;
        long differing = 0;
        for (size_t i = 0; i < row.data.size(); ++i) differing += row.data[i] != tiled.data[i];
        EXPECT_EQ(differing, 0) << name << " " << filter << (packets ? " packets" : " single rays");
      }
    }
  }
}

TEST(TexelStorageRender, HalfLevelsStayWithinHalfRounding) {
  TT_SKIP_IF_SIMD_ENV_UNSUPPORTED();
  for (const char* name : {"default.json", "zone-plate.json"}) {
    const SceneDescription s = scene(name);
    for (const char* filter : {"trilinear", "ewa"}) {
      RenderOptions o = small_options(s);
      o.filter = filter;
      const OutputImage full = render(s, o);
      o.filtering.texel_format = TexelFormat::Half;
      const OutputImage half = render(s, o);
      ASSERT_EQ(full.data.size(), half.data.size());
      double scale = 0.0, worst = 0.0, largest = 0.0;
      for (float v : full.data) scale = std::max(scale, double(std::abs(v)));
      for (size_t i = 0; i < full.data.size(); ++i) {
        const double d = std::abs(double(half.data[i]) - full.data[i]);
        largest = std::max(largest, d);
        worst = std::max(worst, d / (std::ldexp(std::abs(double(full.data[i])), -11) + 1e-6 * scale));
      }
      EXPECT_LE(worst, 1.0) << name << " " << filter;
      EXPECT_GT(largest, 0.0) << name << " " << filter << ": the half levels were not used";
    }
  }
}

}  // namespace
}  // namespace tt
