// libFuzzer target: the `lookup` input, one footprint line at a time, each parsed footprint then
// filtered by every filter on a small 8 x 8 texture. A line must parse or throw tt::Error, and every
// filter result must be finite: a NaN or Inf here is a bug, so it aborts and the fuzzer keeps the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"
#include "texture/prefilter/texture.h"
#include "cli/footprint_parse.h"

namespace {

tt::TexturePtr small_texture() {
  tt::Image img(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) img.at(x, y) = tt::Texel{float(x) / 7.0f, float(y) / 7.0f, float((x + y) % 2), 1.0f};
  return tt::make_texture(std::move(img), "fuzz 8x8");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto filters = [] {
    std::vector<std::unique_ptr<tt::TextureFilter>> out;
    const tt::TexturePtr tex = small_texture();
    for (const tt::FilterEntry& e : tt::filter_catalog()) out.push_back(e.make(tex, tt::FilterOptions{}));
    return out;
  }();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  long line_no = 0;
  while (std::getline(in, line) && line_no < 8) {
    ++line_no;
    std::optional<tt::Footprint> fp;
    try {
      fp = tt::parse_footprint_line(line, "fuzz", line_no);
    } catch (const tt::Error&) {
      continue;
    }
    if (!fp) continue;
    for (const auto& filter : filters) {
      const tt::Texel c = filter->lookup(*fp, nullptr);
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) std::abort();
    }
  }
  return 0;
}
