#include "cli/footprint_parse.h"

#include <cerrno>
#include <cstdlib>

#include "texture/core/error.h"

namespace tt {

std::optional<Footprint> parse_footprint_line(const std::string& line, const std::string& source, long line_no) {
  size_t first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return std::nullopt;
  auto fail = [&](const std::string& why) -> Error {
    return Error(source + " line " + std::to_string(line_no) + ": " + why +
                 " (expected six numbers: u v dudx dvdx dudy dvdy), got '" + line + "'");
  };
  double v[6];
  const char* p = line.c_str();
  for (int i = 0; i < 6; ++i) {
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == '\0' || *p == '\r') throw fail("only " + std::to_string(i) + " number" + (i == 1 ? "" : "s"));
    char* end = nullptr;
    errno = 0;
    v[i] = std::strtod(p, &end);
    if (end == p || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\r'))
      throw fail("field " + std::to_string(i + 1) + " is not a number");
    p = end;  // ERANGE (overflow to inf, underflow to 0) is accepted: both are valid footprints
  }
  while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
  if (*p != '\0') throw fail("more than six fields");
  return Footprint{{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}};
}

}  // namespace tt
