// Properties of whole renders over random small scenes generated here (as scene-file JSON, so the loader
// is on the path too): every colour and AOV value is finite, and the image is the same bits on 1 and 2
// threads (render.h promises a pixel depends only on (seed, x, y, sample), summed in a fixed order).
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "texture/core/error.h"
#include "tracer/render/render.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

using nlohmann::json;

struct SceneGen {
  std::mt19937 rng;
  explicit SceneGen(unsigned seed) : rng(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
  json vec3(double a, double b) { return {uniform(a, b), uniform(a, b), uniform(a, b)}; }

  // A camera, a few textures (every kind), one material of each kind and 2-6 random shapes, some of
  // them meshes with degenerate triangles and without uvs or normals.
  json scene() {
    json s;
    json eye = vec3(-4, 4);
    s["camera"] =
        pick(2)
            ? json{{"type", "perspective"}, {"eye", eye}, {"look_at", vec3(-0.5, 0.5)}, {"fov", uniform(5, 170)}}
            : json{{"type", "orthographic"}, {"eye", eye}, {"look_at", vec3(-0.5, 0.5)}, {"height", uniform(0.5, 6)}};
    s["film"] = {{"width", 13 + pick(8)}, {"height", 9 + pick(8)}, {"spp", 1 + pick(3)},
                 {"seed", pick(1000)},    {"max_depth", pick(6)},  {"filter", pick(2) ? "ewa" : "trilinear"}};
    s["textures"] = {{{"name", "checks"}, {"type", "checker"}, {"checks", 1 + pick(8)}},
                     {{"name", "grid"}, {"type", "generated"}, {"pattern", "uv_grid"}, {"resolution", 32}},
                     {{"name", "zone"}, {"type", "generated"}, {"pattern", "zone_plate"}, {"resolution", 32}}};
    s["materials"] = {{{"name", "checks"}, {"type", "diffuse"}, {"texture", "checks"}},
                      {{"name", "grid"}, {"type", "diffuse"}, {"texture", "grid"}},
                      {{"name", "zone"}, {"type", "diffuse"}, {"texture", "zone"}},
                      {{"name", "mirror"}, {"type", "mirror"}},
                      {{"name", "glass"}, {"type", "glass"}, {"ior", uniform(1.0, 2.5)}}};
    const char* materials[] = {"checks", "grid", "zone", "mirror", "glass"};
    s["shapes"] = json::array();
    for (int i = 0, n = 2 + pick(5); i < n; ++i) {
      json sh = {{"material", materials[pick(5)]}};
      switch (pick(4)) {
        case 0:
          sh.update({{"type", "quad"},
                     {"size", uniform(0.1, 50)},
                     {"transform", {{{"rotate", {{"axis", vec3(-1, 1)}, {"degrees", uniform(0, 360)}}}}}}});
          break;
        case 1: sh.update({{"type", "sphere"}, {"center", vec3(-2, 2)}, {"radius", uniform(0.01, 2)}}); break;
        case 2:
          sh.update({{"type", "cylinder"}, {"radius", uniform(0.05, 2)}, {"y_min", -1.0}, {"y_max", uniform(-0.9, 3)}});
          break;
        default: {
          json pos = json::array(), idx = json::array();
          for (int v = 0; v < 6; ++v) pos.push_back(vec3(-2, 2));
          pos[5] = pos[4];  // the last triangle is degenerate: two corners coincide
          for (int t : {0, 1, 2, 2, 3, 4, 3, 4, 5}) idx.push_back(t);
          sh.update({{"type", "mesh"}, {"positions", pos}, {"indices", idx}});
        }
      }
      s["shapes"].push_back(sh);
    }
    s["lights"] = {
        {{"type", "ambient"}, {"intensity", uniform(0, 1)}},
        {{"type", "directional"}, {"direction", {uniform(-1, 1), -1.0, uniform(-1, 1)}}, {"intensity", uniform(0, 3)}},
        {{"type", "point"}, {"position", vec3(-3, 3)}, {"intensity", uniform(0, 10)}}};
    return s;
  }
};

TEST(PropertyScene, RandomScenesAreFiniteAndIdenticalOnOneAndTwoThreads) {
  int rendered = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("scene seed " + std::to_string(seed));
    SceneGen gen(seed);
    const json doc = gen.scene();
    SceneDescription scene;
    try {
      scene = parse_scene(doc, "random.json", ".");
    } catch (const Error& e) {
      // A random camera can look straight along `up`; that is a clear error, not a failure.
      SCOPED_TRACE(doc.dump());
      EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
      continue;
    }
    RenderOptions opt = options_from_scene(scene);
    opt.threads = 1;
    const OutputImage one = render(scene, opt);
    opt.threads = 2;
    const OutputImage two = render(scene, opt);
    ASSERT_EQ(one.channels, two.channels);
    ASSERT_EQ(one.data.size(), two.data.size());
    long nonfinite = 0, differ = 0;
    for (size_t i = 0; i < one.data.size(); ++i) {
      nonfinite += !std::isfinite(one.data[i]);
      // Bitwise: the same float, not merely close (memcmp semantics, so -0 vs +0 would count).
      differ += std::memcmp(&one.data[i], &two.data[i], sizeof(float)) != 0;
    }
    EXPECT_EQ(nonfinite, 0) << doc.dump();
    EXPECT_EQ(differ, 0) << doc.dump();
    ++rendered;
  }
  EXPECT_GE(rendered, 8) << "too many random scenes were rejected to say anything";
}

}  // namespace
}  // namespace tt
