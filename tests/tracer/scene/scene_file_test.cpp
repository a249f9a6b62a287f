// Scene files: every example scene loads, and every kind of mistake is reported with the exact key path
// and a message that says what was found and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "texture/core/error.h"
#include "tests/support/test_paths.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneFile, EveryExampleSceneLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(test::source_dir()) / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    SceneDescription s;
    ASSERT_NO_THROW(s = load_scene_file(entry.path().string()));
    EXPECT_FALSE(s.shapes.empty());
    for (const ShapeDesc& sh : s.shapes) {
      EXPECT_GE(sh.material, 0);
      EXPECT_LT(sh.material, int(s.materials.size()));
    }
    for (const MaterialDesc& m : s.materials) EXPECT_LT(m.texture, int(s.textures.size()));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  }
  EXPECT_GE(count, 6);  // default, checker-plane, tunnel, zone-plate, mirror-sphere, glass-slab
}

TEST(SceneFile, DefaultSceneResolvesNamesToIndices) {
  const SceneDescription s = load_scene_file(test::source_dir() + "/scenes/default.json");
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].kind, TextureDesc::Kind::GeneratedUvGrid);
  EXPECT_EQ(s.textures[0].resolution, 1024);
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].texture, 0);
  EXPECT_EQ(s.materials[2].kind, MaterialDesc::Kind::Glass);
  EXPECT_EQ(s.materials[2].ior, 1.5);
  ASSERT_EQ(s.shapes.size(), 3u);
  EXPECT_EQ(s.shapes[0].kind, ShapeDesc::Kind::Quad);
  EXPECT_EQ(s.shapes[1].material, 1);  // "chrome"
  EXPECT_EQ(s.shapes[2].material, 2);  // "glass"
  EXPECT_EQ(s.shapes[2].radius, 0.8);
  EXPECT_EQ(s.film.width, 640);
  EXPECT_EQ(s.film.filter, "trilinear");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].kind, LightDesc::Kind::Directional);
  EXPECT_NEAR(glm::length(s.lights[0].direction), 1.0, 1e-12);  // stored normalised
}

TEST(SceneFile, ObjMeshIsReadRelativeToTheSceneWithFlippedV) {
  const std::string dir = test::source_dir() + "/tests/data/scenes";
  const SceneDescription s = load_scene_file(dir + "/obj-mesh.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  const ShapeDesc& sh = s.shapes[0];
  EXPECT_EQ(fs::path(sh.file), fs::absolute(fs::path(dir) / "quad.obj").lexically_normal());
  ASSERT_EQ(sh.mesh.positions.size(), 4u);
  ASSERT_EQ(sh.mesh.uvs.size(), 4u);
  ASSERT_EQ(sh.mesh.normals.size(), 4u);
  ASSERT_EQ(sh.mesh.indices.size(), 6u);  // the quad fanned into two triangles
  // Each corner's OBJ uv is (x + 1, y + 1) / 2, so after the flip v' = 1 - v it must be ((x + 1) / 2, (1 - y) / 2):
  // (-1, -1) -> (0, 1), the bottom row of the image. Exact: halves of small integers.
  for (size_t i = 0; i < 4; ++i) {
    const glm::dvec3 p = sh.mesh.positions[i];
    EXPECT_EQ(sh.mesh.uvs[i], glm::dvec2((p.x + 1) / 2, (1 - p.y) / 2)) << "vertex " << i;
    EXPECT_EQ(sh.mesh.normals[i], glm::dvec3(0, 0, 1));
  }
  std::set<uint32_t> used(sh.mesh.indices.begin(), sh.mesh.indices.end());
  EXPECT_EQ(used.size(), 4u);  // both triangles together use every corner
  // [scale 2, translate (0, 1, 0)] applies in order: (1, 1, 0) -> (2, 2, 0) -> (2, 3, 0). Exact in binary.
  const glm::dvec4 p = sh.transform * glm::dvec4(1, 1, 0, 1);
  EXPECT_EQ(glm::dvec3(p), glm::dvec3(2, 3, 0));
}

// Writes `obj` and a scene using it (with a textured material) into a scratch folder; returns the scene.
std::string scene_with_obj(const std::string& name, const std::string& obj) {
  const std::string dir = test::scratch_dir() + "/obj-" + name;
  fs::create_directories(dir);
  std::ofstream(dir + "/mesh.obj") << obj;
  std::ofstream(dir + "/scene.json") << R"({
    "camera": {"type": "orthographic", "eye": [0, 0, 5], "look_at": [0, 0, 0], "height": 3},
    "textures": [{"name": "grid", "type": "generated", "pattern": "uv_grid", "resolution": 16, "checks": 4}],
    "materials": [{"name": "m", "type": "diffuse", "texture": "grid"}],
    "shapes": [{"type": "mesh", "material": "m", "file": "mesh.obj"}]})";
  return dir + "/scene.json";
}

TEST(SceneFile, ObjWithNormalsOnSomeCornersIsFlatWithAWarning) {
  const std::string path = scene_with_obj("partial",
                                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                          "f 1//1 2//1 3//1\nf 2 4 3\n");
  const SceneDescription s = load_scene_file(path);
  EXPECT_TRUE(s.shapes[0].mesh.normals.empty());
  EXPECT_TRUE(s.shapes[0].mesh.uvs.empty());
  EXPECT_EQ(s.shapes[0].mesh.positions.size(), 4u);  // no normal index left to tell corners apart
  EXPECT_EQ(s.shapes[0].mesh.indices.size(), 6u);
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_NE(s.warnings[0].find("only some corners have normals"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[1].find("shapes[0]: the mesh has no uvs, so texture 'grid' reads uv = 0"), std::string::npos)
      << s.warnings[1];
}

TEST(SceneFile, ObjWithoutFacesNamesTheKeyAndTheFile) {
  const std::string path = scene_with_obj("empty", "v 0 0 0\nv 1 0 0\n");
  const std::string msg = message_of([&] { load_scene_file(path); });
  EXPECT_EQ(msg.rfind(path + ": shapes[0].file: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("mesh.obj: the OBJ file has no faces"), std::string::npos) << msg;
}

// A small valid scene that the bad cases below break one thing at a time.
json base_scene() {
  return json::parse(R"({
    "camera": {"type": "perspective", "eye": [0, 1, 5], "look_at": [0, 0, 0], "fov": 45},
    "film": {"width": 64, "height": 48, "spp": 1, "filter": "trilinear"},
    "textures": [{"name": "grid", "type": "generated", "pattern": "uv_grid", "resolution": 64, "checks": 4}],
    "materials": [{"name": "floor", "type": "diffuse", "texture": "grid"},
                  {"name": "chrome", "type": "mirror"}],
    "shapes": [{"type": "quad", "material": "floor", "size": 10},
               {"type": "sphere", "material": "chrome", "radius": 1, "center": [0, 1, 0]},
               {"type": "mesh", "material": "chrome", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                "indices": [0, 1, 2]}],
    "lights": [{"type": "ambient", "intensity": 0.5}]
  })");
}

TEST(SceneFile, TheBaseSceneOfTheBadCasesIsValid) {
  const SceneDescription s = parse_scene(base_scene(), "bad.json", ".");
  EXPECT_EQ(s.materials[0].albedo, glm::dvec3(1.0));  // a textured diffuse has no tint by default
  EXPECT_EQ(s.shapes[2].mesh.indices.size(), 3u);
}

TEST(SceneFile, MipFilterIsPerTextureAndUnsetByDefault) {
  json doc = base_scene();
  EXPECT_FALSE(parse_scene(doc, "a.json", ".").textures[0].mip_filter.has_value());
  doc["textures"][0]["mip_filter"] = "kaiser";
  EXPECT_EQ(parse_scene(doc, "a.json", ".").textures[0].mip_filter, PyramidKernel::Kaiser);
}

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

TEST(SceneFile, TransformsComposeInTheOrderWritten) {
  json doc = base_scene();
  // Row-major matrix: translation in elements 3, 7, 11.
  doc["shapes"][0]["transform"] = json::parse(R"([{"matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]}])");
  // Rotate +90 degrees about +y (right-handed: x -> -z), then translate: the translation is not rotated.
  doc["shapes"][1]["transform"] =
      json::parse(R"([{"rotate": {"axis": [0, 2, 0], "degrees": 90}}, {"translate": [1, 0, 0]}])");
  const SceneDescription s = parse_scene(doc, "bad.json", ".");
  EXPECT_EQ(apply(s.shapes[0].transform, {0, 0, 0}), glm::dvec3(5, 6, 7));  // exact: integer sums
  const glm::dvec3 p = apply(s.shapes[1].transform, {1, 0, 0});
  // cos(pi / 2) rounds to 6e-17 in double, so the zero components are zero to 1e-15.
  EXPECT_NEAR(p.x, 1.0, 1e-15);
  EXPECT_NEAR(p.y, 0.0, 1e-15);
  EXPECT_NEAR(p.z, -1.0, 1e-15);
}

struct BadCase {
  const char* name;
  std::function<void(json&)> change;
  const char* path;                  // the exact key path in the message
  std::vector<const char*> phrases;  // what the message must also say
};

const BadCase kBadCases[] = {
    {"UnknownKeySuggestsNearest",
     [](json& d) {
       d["shapes"][1].erase("radius");
       d["shapes"][1]["raduis"] = 1;
     },
     "shapes[1].raduis",
     {"unknown key 'raduis'", "did you mean 'radius'?", "valid keys here: center, material"}},
    {"UnknownTopLevelKey",
     [](json& d) {
       d["camra"] = d["camera"];
       d.erase("camera");
     },
     "camra",
     {"unknown key 'camra'", "did you mean 'camera'?"}},
    {"UnknownTransformStep",
     [](json& d) { d["shapes"][0]["transform"] = json::parse(R"([{"translat": [0, 1, 0]}])"); },
     "shapes[0].transform[0].translat",
     {"did you mean 'translate'?"}},
    {"WrongType",
     [](json& d) { d["shapes"][1]["radius"] = "one"; },
     "shapes[1].radius",
     {"got \"one\"", "expected a radius > 0"}},
    {"WrongTypeInsideAList",
     [](json& d) { d["camera"]["eye"][1] = "1"; },
     "camera.eye[1]",
     {"got \"1\"", "expected a number"}},
    {"ListTooShort",
     [](json& d) {
       d["camera"]["eye"] = json::array({0, 1});
     },
     "camera.eye",
     {"got [0,1]", "expected a list of 3 numbers"}},
    {"MissingRequiredKey",
     [](json& d) { d["camera"].erase("eye"); },
     "camera",
     {"missing required key 'eye'", "a list of 3 numbers"}},
    {"MissingShapeType",
     [](json& d) { d["shapes"][0].erase("type"); },
     "shapes[0]",
     {"missing required key 'type'", "quad, sphere, cylinder, mesh, gltf or obj"}},
    {"UnknownShapeType",
     [](json& d) { d["shapes"][1]["type"] = "sphre"; },
     "shapes[1].type",
     {"got \"sphre\"", "did you mean 'sphere'?"}},
    {"UndefinedMaterial",
     [](json& d) { d["shapes"][0]["material"] = "flor"; },
     "shapes[0].material",
     {"undefined material 'flor'", "did you mean 'floor'?", "defined materials: floor, chrome"}},
    {"UndefinedTexture",
     [](json& d) { d["materials"][0]["texture"] = "checks"; },
     "materials[0].texture",
     {"undefined texture 'checks'", "defined textures: grid"}},
    {"DuplicateMaterialName",
     [](json& d) { d["materials"][1]["name"] = "floor"; },
     "materials[1].name",
     {"duplicate material name \"floor\"", "first defined at materials[0]"}},
    {"NegativeRadius",
     [](json& d) { d["shapes"][1]["radius"] = -1; },
     "shapes[1].radius",
     {"got -1", "expected a radius > 0"}},
    {"FovTooWide", [](json& d) { d["camera"]["fov"] = 180; }, "camera.fov", {"got 180", "in (0, 180)"}},
    {"FovZero", [](json& d) { d["camera"]["fov"] = 0; }, "camera.fov", {"got 0", "in (0, 180)"}},
    {"NoSamples", [](json& d) { d["film"]["spp"] = 0; }, "film.spp", {"got 0", "sample count in 1..65536"}},
    {"FilmTooWide", [](json& d) { d["film"]["width"] = 16385; }, "film.width", {"got 16385", "1..16384"}},
    {"FractionalHeight", [](json& d) { d["film"]["height"] = 10.5; }, "film.height", {"got 10.5", "an integer"}},
    {"UnknownFilter",
     [](json& d) { d["film"]["filter"] = "trilinar"; },
     "film.filter",
     {"got \"trilinar\"", "expected a filter name: ", "trilinear", "did you mean 'trilinear'?"}},
    {"ZeroUp",
     [](json& d) {
       d["camera"]["up"] = json::array({0, 0, 0});
     },
     "camera.up",
     {"non-zero up vector"}},
    {"UpAlongView",
     [](json& d) {
       d["camera"]["up"] = json::array({0, -1, -5});
     },
     "camera.up",
     {"not parallel to the view direction"}},
    {"DefaultUpAlongView",
     [](json& d) {
       d["camera"]["eye"] = json::array({0, 5, 0});
     },
     "camera.up",
     {"got [0.0,1.0,0.0] (the default)", "not parallel to the view direction"}},
    {"EyeBeyondRange",
     [](json& d) {
       d["camera"]["eye"] = json::array({1e308, 0, 0});
       d["camera"]["look_at"] = json::array({-1e308, 0, 0});
     },
     "camera.look_at",
     {"fits in a double"}},
    {"EyeAtLookAt",
     [](json& d) { d["camera"]["look_at"] = d["camera"]["eye"]; },
     "camera.look_at",
     {"got [0,1,5]", "different from eye"}},
    {"NegativeColour",
     [](json& d) {
       d["materials"][1]["reflectance"] = json::array({1, -0.5, 1});
     },
     "materials[1].reflectance[1]",
     {"got -0.5", "a number >= 0"}},
    {"BadWrapMode",
     [](json& d) { d["textures"][0]["wrap"] = "repat"; },
     "textures[0].wrap",
     {"got \"repat\"", "a wrap mode (repeat, clamp, mirror, black)"}},
    {"BadMipFilter",
     [](json& d) { d["textures"][0]["mip_filter"] = "lanczos"; },
     "textures[0].mip_filter",
     {"got \"lanczos\"", "a pyramid low-pass filter: box, tent, lanczos3 or kaiser"}},
    {"MipFilterOnTheProceduralChecker",
     [](json& d) { d["textures"][0] = json::parse(R"({"name": "grid", "type": "checker", "mip_filter": "tent"})"); },
     "textures[0].mip_filter",
     {"unknown key 'mip_filter'", "valid keys here: checks"}},
    {"KeyNotForThisPattern",
     [](json& d) { d["textures"][0]["pattern"] = "zone_plate"; },
     "textures[0].checks",
     {"does not apply to pattern 'zone_plate'"}},
    {"MoreChecksThanTexels",
     [](json& d) { d["textures"][0]["checks"] = 65; },
     "textures[0].checks",
     {"got 65", "at most the resolution (64)"}},
    {"MissingImageFile",
     [](json& d) { d["textures"][0] = json::parse(R"({"name": "grid", "type": "image", "file": "no-such.png"})"); },
     "textures[0].file",
     {"got \"no-such.png\"", "no file", "no-such.png"}},
    {"ZeroRotationAxis",
     [](json& d) { d["shapes"][1]["transform"] = json::parse(R"([{"rotate": {"axis": [0, 0, 0], "degrees": 30}}])"); },
     "shapes[1].transform[0].rotate.axis",
     {"non-zero rotation axis"}},
    {"TwoOpsInOneStep",
     [](json& d) { d["shapes"][1]["transform"] = json::parse(R"([{"translate": [0, 0, 0], "scale": 2}])"); },
     "shapes[1].transform[0]",
     {"expected one of {\"translate\""}},
    {"ZeroScale",
     [](json& d) { d["shapes"][1]["transform"] = json::parse(R"([{"scale": [1, 0, 1]}])"); },
     "shapes[1].transform[0].scale",
     {"non-zero scale factors"}},
    {"ProjectiveMatrix",
     [](json& d) {
       d["shapes"][1]["transform"] = json::parse(R"([{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}])");
     },
     "shapes[1].transform[0].matrix",
     {"last row is 0, 0, 0, 1"}},
    {"CylinderUpsideDown",
     [](json& d) {
       d["shapes"][1] =
           json::parse(R"({"type": "cylinder", "material": "chrome", "radius": 1, "y_min": 2, "y_max": 1})");
     },
     "shapes[1].y_max",
     {"got 1.0", "greater than y_min (2.0)"}},
    {"MeshIndexOutOfRange",
     [](json& d) { d["shapes"][2]["indices"][2] = 3; },
     "shapes[2].indices[2]",
     {"got 3", "below the 3 positions"}},
    {"MeshIndicesNotTriangles",
     [](json& d) { d["shapes"][2]["indices"].push_back(0); },
     "shapes[2].indices",
     {"got 4 indices", "multiple of 3"}},
    {"MeshWithoutIndices",
     [](json& d) { d["shapes"][2].erase("indices"); },
     "shapes[2]",
     {"missing required key 'indices'"}},
    {"ZeroLightDirection",
     [](json& d) { d["lights"][0] = json::parse(R"({"type": "directional", "direction": [0, 0, 0]})"); },
     "lights[0].direction",
     {"non-zero direction"}},
    {"NotAnObject", [](json& d) { d = json::array(); }, "(top level)", {"got []", "a scene object"}},
};

// One test for the whole table (a process per case would cost more in start-up than the cases do).
TEST(SceneFile, BadScenesNameThePathAndWhatWasExpected) {
  for (const BadCase& c : kBadCases) {
    SCOPED_TRACE(c.name);
    json doc = base_scene();
    c.change(doc);
    const std::string msg = message_of([&] { parse_scene(doc, "bad.json", "."); });
    EXPECT_EQ(msg.rfind(std::string("bad.json: ") + c.path + ": ", 0), 0u) << msg;
    for (const char* p : c.phrases) EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
  }
}

void collect_pointers(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object())
    for (const auto& [k, v] : j.items()) collect_pointers(v, at / k, out);
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) collect_pointers(j[i], at / i, out);
}

// Every value of the base scene (leaves and containers alike) replaced by every kind of wrong value:
// each result either loads or throws tt::Error naming the file. Anything else (a JSON type error from a
// value the schema let through, a crash) would be a hole between the schema and the reader.
TEST(SceneFile, AnyWrongValueAnywhereGivesAnErrorNotACrash) {
  const json base = base_scene();
  std::vector<json::json_pointer> pointers;
  collect_pointers(base, json::json_pointer(), pointers);
  const json replacements[] = {
      "text", -1, 0, 1e300, -1e300, 2.5, json::array(), json::object(), json::array({1, 2, 3}), nullptr, true};
  int loaded = 0, rejected = 0;
  for (const auto& ptr : pointers) {
    if (ptr.empty()) continue;
    for (const json& r : replacements) {
      json doc = base;
      doc[ptr] = r;
      try {
        parse_scene(doc, "bad.json", ".");
        ++loaded;
      } catch (const Error& e) {
        ++rejected;
        ASSERT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u)
            << ptr.to_string() << " = " << r.dump() << ": " << e.what();
      } catch (const std::exception& e) {
        FAIL() << ptr.to_string() << " = " << r.dump() << " escaped as: " << e.what();
      }
    }
  }
  EXPECT_GT(rejected, loaded);  // most wrong values are wrong; some (a number for a number) are fine
}

// The same for every key removed in turn: a missing optional key takes its default, a missing required
// one is an Error.
TEST(SceneFile, AnyKeyRemovedGivesAnErrorOrTheDefault) {
  const json base = base_scene();
  std::vector<json::json_pointer> pointers;
  collect_pointers(base, json::json_pointer(), pointers);
  for (const auto& ptr : pointers) {
    if (ptr.empty() || !base[ptr.parent_pointer()].is_object()) continue;
    json doc = base;
    doc[ptr.parent_pointer()].erase(ptr.back());
    try {
      parse_scene(doc, "bad.json", ".");
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "without " << ptr.to_string() << " escaped as: " << e.what();
    }
  }
}

// Malformed JSON is reported by line and column (1-based, counted in characters of the line).
TEST(SceneFile, MalformedJsonNamesLineAndColumn) {
  const std::string text = "{\n  \"camera\": {\n    \"type\": \"perspective\",,\n  }\n}\n";
  const std::string msg = message_of([&] { parse_json_text(text, "bad.json"); });
  // Line 3 is `    "type": "perspective",,`; the second comma is its 27th character.
  EXPECT_EQ(msg.rfind("bad.json:3:27: malformed JSON: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("syntax error"), std::string::npos) << msg;
}

TEST(SceneFile, TruncatedJsonPointsAtTheEnd) {
  const std::string text = "{\"camera\": [1, 2";
  const std::string msg = message_of([&] { parse_json_text(text, "bad.json"); });
  EXPECT_EQ(msg.rfind("bad.json:1:", 0), 0u) << msg;
  EXPECT_NE(msg.find("unexpected end of input"), std::string::npos) << msg;
}

TEST(SceneFile, RepeatedKeyIsAnError) {
  const std::string text = R"({"shapes": [{"type": "sphere", "radius": 1, "radius": 2}]})";
  const std::string msg = message_of([&] { parse_json_text(text, "bad.json"); });
  EXPECT_EQ(msg, "bad.json: shapes[0].radius: duplicate key 'radius' (each key may appear once)");
}

TEST(SceneFile, NumberBeyondDoubleRangeIsAnError) {
  // JSON cannot say NaN or infinity; a literal too large for a double must not turn into one.
  const std::string text = "{\"camera\":\n  {\"eye\": [0, 1e400, 0]}}";
  const std::string msg = message_of([&] { parse_json_text(text, "bad.json"); });
  EXPECT_EQ(msg,
            "bad.json:2:15: malformed JSON: the number 1e400 is beyond the double range; expected a finite number");
}

TEST(SceneFile, OverflowingTransformIsAnError) {
  json doc = base_scene();
  doc["shapes"][1]["transform"] = json::parse(R"([{"scale": 1e200}, {"scale": 1e200}])");
  const std::string msg = message_of([&] { parse_scene(doc, "bad.json", "."); });
  EXPECT_EQ(msg,
            "bad.json: shapes[1].transform: the composed transform overflows; expected factors of a sensible size");
}

TEST(SceneFile, MissingSceneFileNamesIt) {
  const std::string msg = message_of([] { load_scene_file("/nonexistent/scene.json"); });
  EXPECT_EQ(msg, "/nonexistent/scene.json: cannot open the scene file");
}

}  // namespace
}  // namespace tt
