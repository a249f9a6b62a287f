#pragma once
// Small 8-bit PNG fixtures written once into the scratch folder, and the tracer command line, for the
// CLI suites.
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "tests/support/test_paths.h"

namespace tt::test {

// Writes `texels` (w * h * channels bytes, row 0 first) as scratch_dir()/name and returns the path.
inline std::string write_png8(const std::string& name, int w, int h, int channels,
                              const std::vector<unsigned char>& texels) {
  const std::string path = scratch_dir() + "/" + name;
  auto out = OIIO::ImageOutput::create(path);
  out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8));
  out->write_image(OIIO::TypeDesc::UINT8, texels.data());
  out->close();
  return path;
}

inline std::string tracer_command(const std::string& args) { return tracer_exe() + " " + args; }

}  // namespace tt::test
