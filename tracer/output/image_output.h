#pragma once
// Output image files: what the renderer writes and what `tracer compare` reads back.
//
// An OutputImage is a stack of named float32 channels, interleaved, row 0 = the top row of the picture.
// Colour channels are linear light. When an "A" channel is present, R, G and B are premultiplied by it
// (associated alpha, the OpenEXR convention).
//
// File formats, chosen by the extension (case-insensitive):
//   .exr  every channel, linear, float32 (or half where asked), lossless ZIP compression, written with
//         OpenEXR. EXR files store channels sorted by name; the writer records the original order in a
//         string-vector attribute "channelOrder" so read_image gives back the same order.
//   .png  R, G, B (and A when present) as 8-bit. Colour is un-premultiplied (PNG stores straight alpha),
//         clamped to [0, 1] and encoded with the sRGB transfer function, rounded to nearest; alpha stays
//         linear. Other channels are not written.
//
// A write never leaves a half-written file under the final name: it goes to a temporary file in the same
// folder, which is renamed over the final name only when complete and removed on any failure.
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tracer/output/pixel_window.h"

namespace tt {

// std::allocator, except that value-initialisation (resize, the size constructor) leaves the elements
// unwritten. The renderer writes every value of its image from the tiles, in parallel, so each core
// touches its own values first; a serial zero fill before them would be a serial pass over the whole frame
// (docs/simd.md, "Three more steps", has its cost).
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using ImageValues = std::vector<float, UninitializedAllocator<float>>;

struct OutputImage {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // e.g. {"R","G","B","A","uv.u","uv.v","depth","N.x",...}
  // width * height * channels.size(), pixel by pixel. ImageValues: a resize leaves new values unwritten
  // (garbage, not zeros); make_output_image fills them.
  ImageValues data;

  float* pixel(int x, int y) { return data.data() + offset(x, y); }
  const float* pixel(int x, int y) const { return data.data() + offset(x, y); }
  int channel(std::string_view name) const;  // index into channels, or -1

 private:
  size_t offset(int x, int y) const { return (size_t(y) * size_t(width) + size_t(x)) * channels.size(); }
};

// A width x height image with the given channels, every value `fill`.
OutputImage make_output_image(int width, int height, std::vector<std::string> channels, float fill = 0.0f);
// The same with its values left unwritten, for a caller that writes every one (the renderer's tiles).
OutputImage make_unwritten_output_image(int width, int height, std::vector<std::string> channels);

// Per-channel storage choice for EXR. Half (16-bit float) keeps ~3 decimal digits and overflows above
// 65504, so it suits colour but not depth or uv; the default is float32 everywhere.
struct ImageWriteOptions {
  bool all_half = false;                   // every channel as half
  std::vector<std::string> half_channels;  // these channels as half (names not in the image are an error)
  // EXR only. When display_width > 0 the image is `data_window` of a display_width x display_height
  // picture: OpenEXR's data window inside its display window, so viewers place it and `tracer merge`
  // can assemble windows. The image's size must be the window's, and the window must lie inside.
  int display_width = 0, display_height = 0;
  PixelWindow data_window;
  std::vector<std::pair<std::string, std::string>> attributes;  // EXR only: extra string attributes
};

// What read_image saw in a file besides its pixels. For files without a window (PNG, and EXR whose data
// window is its display window) data_window is the whole image and the display size the image's size.
struct ImageFileInfo {
  int display_width = 0, display_height = 0;
  PixelWindow data_window;
  std::vector<std::pair<std::string, std::string>> attributes;  // EXR string attributes, by name
};

// Writes `img` to `path` (format from the extension). Any NaN or Inf value is written as 0 and counted; a
// warning naming the count goes to stderr (the renderer is meant to produce none: this is a last guard).
// Throws tt::Error naming the path and the reason: unknown extension, missing or unwritable folder, a PNG
// without R, G, B, inconsistent sizes, or the library's own failure message.
void write_image(const std::string& path, const OutputImage& img, const ImageWriteOptions& options = {});

// Checks, before a render starts, that `path` has a known extension, is not a folder, and that its folder
// exists (or, with create_dirs, is created) and is writable. Creates nothing but the missing folders.
void check_output_path(const std::string& path, bool create_dirs = true);

// True for the extensions write_image knows (".exr", ".png").
bool is_output_extension(std::string_view path);

// Reads an image back as linear float. EXR: every channel, in the order it was written when the file
// carries "channelOrder", otherwise R, G, B, A first and the rest as stored. Other formats (PNG, JPEG, ...)
// through OpenImageIO: 8/16-bit colour decoded from sRGB to linear, alpha kept linear and colour
// premultiplied by it (so a PNG written by write_image reads back as the premultiplied original, to within
// the 8-bit quantisation); grey files expand to R = G = B. Throws tt::Error naming the path.
// An EXR's data window is read as the image (its pixel (0, 0) is the window's top-left); `info`, when
// given, receives the window, the display size and the string attributes.
OutputImage read_image(const std::string& path);
OutputImage read_image(const std::string& path, ImageFileInfo* info);

}  // namespace tt
