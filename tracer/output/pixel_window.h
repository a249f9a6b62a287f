#pragma once
// A rectangle of pixels of a larger image: what `tracer render --crop` renders, what an EXR part's data
// window records, and what `tracer merge` assembles.
//
// The written form is "x0,y0,x1,y1" with x1 and y1 exclusive, so a 256x256 image splits into
// "0,0,128,128" and "128,0,256,128" with no pixel counted twice, and width = x1 - x0. (`tracer compare
// --crop` takes x,y,w,h instead.)
#include <optional>
#include <string>
#include <string_view>

namespace tt {

struct PixelWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool operator==(const PixelWindow&) const = default;
};

std::string to_string(const PixelWindow& w);  // "x0,y0,x1,y1"

// Four comma-separated integers with x0 < x1 and y0 < y1, or nothing when `text` is not that.
std::optional<PixelWindow> parse_pixel_window(std::string_view text);

// True when the window is non-empty and lies inside a width x height image.
bool inside(const PixelWindow& w, int width, int height);

}  // namespace tt
