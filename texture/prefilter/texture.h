#pragma once
// A texture: its level-0 image in linear light, what it was loaded from, and the structures built from
// it on first use (shared by every filter that needs them, built once even when asked from many threads).
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

#include "texture/core/color_space.h"
#include "texture/image/image.h"
#include "texture/prefilter/pyramid.h"

namespace tt {

struct TextureInfo {
  std::string source;                           // file path, or a description for generated textures
  int channels = 4;                             // channels in the source (1..4); storage always holds 4
  std::string source_type = "float";            // "uint8", "uint16", "half", "float", ...
  ColorSpace color_space = ColorSpace::Linear;  // how the source was encoded (storage is linear)
};

class Texture {
 public:
  Texture(Image base, TextureInfo info) : base_(std::move(base)), info_(std::move(info)) {}
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  const Image& base() const { return base_; }
  const TextureInfo& info() const { return info_; }
  int width() const { return base_.width; }
  int height() const { return base_.height; }

  // The pyramid built with `filter`; taps beyond the edge follow `wrap` (box never leaves the image, so
  // its pyramid is one whatever the wrap). Built on first request, then shared; safe from any thread.
  // `layout` orders the texels of every level and `format` stores them (level 0 included: a tiled or
  // non-float32 pyramid holds its own copy).
  const MipPyramid& pyramid(PyramidKernel filter = PyramidKernel::Box, WrapMode wrap = {},
                            TexelLayout layout = TexelLayout::RowMajor,
                            TexelFormat format = TexelFormat::Float32) const;

 private:
  Image base_;
  TextureInfo info_;
  mutable std::mutex pyramids_mutex_;
  mutable std::map<std::tuple<PyramidKernel, Wrap, Wrap, TexelLayout, TexelFormat>, std::unique_ptr<MipPyramid>>
      pyramids_;
};

using TexturePtr = std::shared_ptr<const Texture>;

// The default limit on what loading one texture may allocate: 4 GiB, the storage of a 16384 x 16384
// texture (loading one that large from an 8-bit RGBA file needs 6 GiB, see load_texture). Checked against
// the size the file declares, before anything is allocated.
inline constexpr size_t kDefaultTextureBudgetBytes = size_t(4) << 30;

// Reads any image OpenImageIO reads (PNG, JPEG, TIFF, EXR, HDR, ...; 8/16-bit, half, float; 1-4
// channels, more are cut to the first four). Auto colour: integer formats are sRGB, float formats linear.
// Throws Error naming the file for a missing, unreadable, empty or truncated image, for a volume or deep
// image, for records whose declared sizes do not fit the file (texture/image/declared_sizes.h), and for one
// whose declared size would need more than `budget_bytes` to load: 16 bytes a texel of storage plus the
// file's own pixel bytes twice (our copy, and the whole-image copy a reader such as PNG's keeps), a row
// of whole tiles for tiled files and a row of floats (the message gives both sizes). Only the reader the
// extension names parses the file; a file without a known extension is probed by every reader.
TexturePtr load_texture(const std::string& path, ColorSpaceChoice color = ColorSpaceChoice::Auto,
                        size_t budget_bytes = kDefaultTextureBudgetBytes);

// A texture from texels already in linear light (generated textures, tests).
TexturePtr make_texture(Image base, std::string description = "generated");

}  // namespace tt
