#include "tracer/output/pixel_window.h"

#include <sstream>

namespace tt {

std::string to_string(const PixelWindow& w) {
  return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," + std::to_string(w.y1);
}

std::optional<PixelWindow> parse_pixel_window(std::string_view text) {
  std::istringstream in{std::string(text)};
  PixelWindow w;
  char c1 = 0, c2 = 0, c3 = 0, extra = 0;
  if (!(in >> w.x0 >> c1 >> w.y0 >> c2 >> w.x1 >> c3 >> w.y1) || c1 != ',' || c2 != ',' || c3 != ',' || (in >> extra) ||
      w.x1 <= w.x0 || w.y1 <= w.y0)
    return std::nullopt;
  return w;
}

bool inside(const PixelWindow& w, int width, int height) {
  return w.x0 >= 0 && w.y0 >= 0 && w.x1 <= width && w.y1 <= height && w.width() > 0 && w.height() > 0;
}

}  // namespace tt
