// Properties of `lookup` over random footprint lines: every line is either parsed or rejected with an
// Error naming its line, and every filter of the catalogue (the negative-weight ones too, which
// tests/texture/filters/filter_range_test.cpp skips because their range bound does not hold) returns finite RGBA
// for whatever the parser accepts, including nan, inf, 1e308 and subnormal derivatives.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/core/error.h"
#include "texture/filters/filter_registry.h"
#include "cli/footprint_parse.h"

namespace tt {
namespace {

// One field as text: ordinary numbers mostly, then the spellings strtod accepts for the extremes.
std::string field(std::mt19937& rng) {
  static const char* const odd[] = {"nan",   "-nan",   "inf", "-inf", "1e308",     "-1e308",
                                    "1e999", "4e-320", "0",   "-0",   "0x1p-1074", "1e-30"};
  std::uniform_int_distribution<int> kind(0, 2 * int(std::size(odd)) - 1);
  const int k = kind(rng);
  if (k < int(std::size(odd))) return odd[k];
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g",
                std::uniform_real_distribution<double>(-4.0, 4.0)(rng) *
                    std::pow(10.0, std::uniform_int_distribution<int>(-6, 2)(rng)));
  return buf;
}

TEST(PropertyFootprint, EveryFilterIsFiniteForEveryParsedLine) {
  TexturePtr tex = make_texture(test::random_image(11, 6, 7));
  std::mt19937 rng(2024);
  long parsed = 0, rejected = 0;
  std::vector<std::string> lines;
  for (int i = 0; i < 300; ++i) {
    const int n = i % 10 == 0 ? 5 : 6;  // every tenth line has a field missing
    std::string line;
    for (int f = 0; f < n; ++f) line += (f ? " " : "") + field(rng);
    lines.push_back(line);
  }
  for (const FilterEntry& entry : filter_catalog()) {
    SCOPED_TRACE(entry.name);
    FilterOptions opt;
    opt.reference_samples = 16;  // only finiteness is asserted; accuracy is not at stake
    auto filter = entry.make(tex, opt);
    for (size_t i = 0; i < lines.size(); ++i) {
      std::optional<Footprint> fp;
      try {
        fp = parse_footprint_line(lines[i], "random", long(i + 1));
      } catch (const Error& e) {
        ++rejected;
        EXPECT_NE(std::string(e.what()).find("random line " + std::to_string(i + 1)), std::string::npos) << e.what();
        continue;
      }
      ASSERT_TRUE(fp) << lines[i];
      ++parsed;
      const Texel c = filter->lookup(*fp, nullptr);
      EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a))
          << "line '" << lines[i] << "' gave " << c.r << " " << c.g << " " << c.b << " " << c.a;
    }
  }
  // 30 lines of 5 fields per filter are rejected, the 270 others all parse (every field is a number).
  EXPECT_EQ(rejected, 30 * long(filter_catalog().size()));
  EXPECT_EQ(parsed, 270 * long(filter_catalog().size()));
}

}  // namespace
}  // namespace tt
