// libFuzzer target: the scene loader, from the bytes of a file to a resolved SceneDescription. Any input
// must give a scene or a tt::Error; everything else (a crash, a sanitizer report, another exception)
// is a bug. Relative paths resolve against a folder that does not exist, so no file is ever read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "texture/core/error.h"
#include "tracer/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tt::parse_scene(tt::parse_json_text(text, "fuzz.json"), "fuzz.json", "/nonexistent-fuzz-dir");
  } catch (const tt::Error&) {
  }
  return 0;
}
