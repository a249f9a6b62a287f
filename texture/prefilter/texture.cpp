#include "texture/prefilter/texture.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include <OpenEXR/ImfHeader.h>
#include <OpenImageIO/imageio.h>

#include "texture/core/error.h"
#include "texture/image/declared_sizes.h"

namespace tt {

const MipPyramid& Texture::pyramid(PyramidKernel filter, WrapMode wrap, TexelLayout layout, TexelFormat format) const {
  if (filter == PyramidKernel::Box) wrap = {};
  std::lock_guard lock(pyramids_mutex_);
  auto& slot = pyramids_[{filter, wrap.u, wrap.v, layout, format}];
  if (!slot) slot = std::make_unique<MipPyramid>(base_, filter, wrap, layout, format);
  return *slot;
}

TexturePtr make_texture(Image base, std::string description) {
  TextureInfo info;
  info.source = std::move(description);
  return std::make_shared<const Texture>(std::move(base), std::move(info));
}

namespace {

bool is_integer_format(OIIO::TypeDesc t) {
  return t.basetype != OIIO::TypeDesc::FLOAT && t.basetype != OIIO::TypeDesc::HALF &&
         t.basetype != OIIO::TypeDesc::DOUBLE;
}

// Expands n source channels to RGBA: grey -> (g, g, g, 1), grey-alpha -> (g, g, g, a), RGB -> alpha 1.
Texel expand(const float* p, int n) {
  switch (n) {
    case 1: return Texel(p[0], p[0], p[0], 1.0f);
    case 2: return Texel(p[0], p[0], p[0], p[1]);
    case 3: return Texel(p[0], p[1], p[2], 1.0f);
    default: return Texel(p[0], p[1], p[2], p[3]);
  }
}

// One row of native pixels (each channel in its own format, as EXR allows) to nchannels floats per
// pixel; integer formats map to [0, 1] as OpenImageIO's own conversion does.
bool to_float_row(const OIIO::ImageSpec& spec, const unsigned char* src, float* dst) {
  const OIIO::stride_t native_pixel = OIIO::stride_t(spec.pixel_bytes(true));
  const OIIO::stride_t float_pixel = OIIO::stride_t(spec.nchannels * sizeof(float));
  size_t offset = 0;
  for (int c = 0; c < spec.nchannels; ++c) {
    const OIIO::TypeDesc format = spec.channelformat(c);
    if (!OIIO::convert_image(1, spec.width, 1, 1, src + offset, format, native_pixel, OIIO::AutoStride,
                             OIIO::AutoStride, dst + c, OIIO::TypeFloat, float_pixel, OIIO::AutoStride,
                             OIIO::AutoStride))
      return false;
    offset += format.size();
  }
  return true;
}

// OpenEXR's reader allocates its tile buffers from the tile size in the header while the file is being
// opened, before the declared sizes can be checked here (a 64-byte header declaring 16384 x 16384 tiles
// costs gigabytes). OpenEXR can refuse such headers itself; tiles are 32 to 256 texels on a side in
// practice (64 is its own default), so 2048 leaves room for any real file.
constexpr int kMaxExrTileSide = 2048;

void limit_openexr_headers() {
  static std::once_flag once;  // the limit is global to the process: set it once, before any open
  std::call_once(once, [] { Imf::Header::setMaxTileSize(kMaxExrTileSide, kMaxExrTileSide); });
}

double round_up(double n, int multiple) { return std::ceil(n / multiple) * multiple; }

// What loading the declared image costs at most, from its header alone: the RGBA float storage, the
// file's own pixel bytes twice (our copy, and the whole-image copy some readers such as PNG's keep), one
// row of whole tiles that a tiled reader decodes edge tiles into, and one row of floats for the
// conversion. In double, so no product of header numbers overflows.
double load_bytes(const OIIO::ImageSpec& spec) {
  const double texels = double(spec.width) * double(spec.height);
  const double native = double(spec.pixel_bytes(true));
  double need = texels * (double(kBytesPerTexel) + 2.0 * native) + double(spec.width) * spec.nchannels * sizeof(float);
  if (spec.tile_width > 0)
    need +=
        round_up(spec.width, spec.tile_width) * std::max(spec.tile_height, 1) * std::max(spec.tile_depth, 1) * native;
  return need;
}

}  // namespace

TexturePtr load_texture(const std::string& path, ColorSpaceChoice color, size_t budget_bytes) {
  limit_openexr_headers();
  if (auto problem = declared_size_problem(path)) throw Error(path + ": cannot read texture: " + *problem);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // colour decode must see straight, not premultiplied
  // Only the reader the extension names parses the file: when it fails, ImageInput::open (and create
  // given the file's name) hands the bytes to every other reader in turn (WebP's, DICOM's, ...), each
  // trusting sizes in what it takes for its own header. Created from the bare extension, OpenImageIO
  // does not probe; a file without a known extension still goes through the search.
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  auto in = ext.empty() ? nullptr : OIIO::ImageInput::create(ext, false, &config);
  if (!in) in = OIIO::ImageInput::create(path, false, &config);
  OIIO::ImageSpec opened;
  if (!in || !in->open(path, opened, config)) {
    std::string why = in ? in->geterror() : OIIO::geterror();
    if (why.empty()) why = OIIO::geterror();
    throw Error(path + ": cannot read texture" + (why.empty() ? "" : ": " + why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw Error(path + ": texture has no texels (" + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                ", " + std::to_string(spec.nchannels) + " channels)");
  if (spec.depth > 1 || spec.deep)
    throw Error(path + ": " + (spec.deep ? "a deep image" : std::to_string(spec.depth) + " slices deep (a volume)") +
                " is not a texture; expected a flat 2D image");
  const int w = spec.width, h = spec.height, nc = spec.nchannels, used = std::min(nc, 4);
  const double need = load_bytes(spec);
  if (need > double(budget_bytes))
    throw Error(path + ": texture of " + std::to_string(w) + " x " + std::to_string(h) + " x " + std::to_string(nc) +
                " channels needs " + std::to_string(size_t(need / (1024 * 1024))) +
                " MiB to load, more than the budget of " + std::to_string(budget_bytes / (1024 * 1024)) + " MiB");
  // Read in the file's own format, straight into this buffer: asked for float, OpenImageIO converts
  // through a scratch buffer of at least 64 MiB, and of 64 whole scanlines when they are wide, which no
  // budget on the declared size can bound (a 1-row image of many channels asks for gigabytes).
  const size_t native_pixel = spec.pixel_bytes(true);
  const size_t native_row = size_t(w) * native_pixel;
  std::vector<unsigned char> native(native_row * size_t(h));
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeUnknown, native.data())) {
    throw Error(path + ": cannot decode texture: " + in->geterror());
  }
  TextureInfo info;
  info.source = path;
  info.channels = used;
  info.source_type = spec.format.c_str();
  const bool srgb =
      color == ColorSpaceChoice::SRGB || (color == ColorSpaceChoice::Auto && is_integer_format(spec.format));
  info.color_space = srgb ? ColorSpace::SRGB : ColorSpace::Linear;

  Image base(w, h);
  std::vector<float> row(size_t(w) * size_t(nc));
  for (int y = 0; y < h; ++y) {
    if (!to_float_row(spec, native.data() + size_t(y) * native_row, row.data()))
      throw Error(path + ": cannot decode texture: no conversion from " + std::string(spec.format.c_str()) +
                  " to float");
    for (int x = 0; x < w; ++x) {
      Texel t = expand(&row[size_t(x) * size_t(nc)], used);
      if (srgb)
        for (int c = 0; c < 3; ++c) t[c] = srgb_to_linear(t[c]);
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(t[c])) t[c] = 0.0f;  // a NaN or Inf texel would poison every average over it
      base.texels[size_t(y) * size_t(w) + size_t(x)] = t;
    }
  }
  return std::make_shared<const Texture>(std::move(base), std::move(info));
}

}  // namespace tt
