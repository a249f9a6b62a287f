#pragma once
// A film resolution given on the command line as WxH (or Wxh), 1 <= W, H <= 65536.
#include <string>

namespace tt {

// Parses `text` into w and h; throws Error "<option>: '<text>' is not a resolution; expected WxH ..." for
// anything else.
void parse_film_resolution(const std::string& text, const std::string& option, int& w, int& h);

}  // namespace tt
