// libFuzzer target: the image loader (load_texture through OpenImageIO). The first byte picks the
// extension the rest is saved under (png, jpg, exr, hdr, tif), so each reader is reached directly; a
// 64 MiB budget keeps a lying header from allocating more. Any input must give a texture or a tt::Error.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "texture/core/error.h"
#include "texture/prefilter/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExt[] = {"png", "jpg", "exr", "hdr", "tif"};
  const std::string path = "/tmp/tt-fuzz-image-" + std::to_string(getpid()) + "." + kExt[data[0] % 5];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    tt::load_texture(path, tt::ColorSpaceChoice::Auto, size_t(64) << 20);
  } catch (const tt::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
