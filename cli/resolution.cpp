#include "cli/resolution.h"

#include <sstream>

#include "texture/core/error.h"

namespace tt {

void parse_film_resolution(const std::string& text, const std::string& option, int& w, int& h) {
  std::istringstream in(text);
  char x = 0, extra = 0;
  const bool ok = (in >> w >> x >> h) && (x == 'x' || x == 'X') && !(in >> extra);
  if (!ok || w < 1 || h < 1 || w > 65536 || h > 65536)
    throw Error(option + ": '" + text + "' is not a resolution; expected WxH with 1 <= W, H <= 65536, e.g. 640x360");
}

}  // namespace tt
