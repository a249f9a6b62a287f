#include "texture/texture.h"

#include <cmath>

#include <OpenImageIO/imageio.h>

#include "texture/error.h"

namespace tt {

const MipPyramid& Texture::pyramid(MipFilter filter, WrapMode wrap, TexelLayout layout) const {
  if (filter == MipFilter::Box) wrap = {};
  std::lock_guard lock(pyramids_mutex_);
  auto& slot = pyramids_[{filter, wrap.u, wrap.v, layout}];
  if (!slot) slot = std::make_unique<MipPyramid>(base_, filter, wrap, layout);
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

}  // namespace

TexturePtr load_texture(const std::string& path, ColorSpaceChoice color, size_t budget_bytes) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // colour decode must see straight, not premultiplied
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string why = OIIO::geterror();
    throw Error(path + ": cannot read texture" + (why.empty() ? "" : ": " + why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw Error(path + ": texture has no texels (" + std::to_string(spec.width) + " x " +
                std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
  const int w = spec.width, h = spec.height, nc = spec.nchannels, used = std::min(nc, 4);
  // Both the float decode buffer and the RGBA storage must fit; computed in double so no product overflows.
  const double texels = double(w) * double(h);
  const double need = texels * double(kBytesPerTexel + sizeof(float) * size_t(nc));
  if (need > double(budget_bytes))
    throw Error(path + ": texture of " + std::to_string(w) + " x " + std::to_string(h) + " x " +
                std::to_string(nc) + " channels needs " + std::to_string(size_t(need / (1024 * 1024))) +
                " MiB to load, more than the budget of " + std::to_string(budget_bytes / (1024 * 1024)) + " MiB");
  std::vector<float> raw(size_t(w) * size_t(h) * size_t(nc));
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, raw.data())) {
    throw Error(path + ": cannot decode texture: " + in->geterror());
  }
  TextureInfo info;
  info.source = path;
  info.channels = used;
  info.source_type = spec.format.c_str();
  const bool srgb = color == ColorSpaceChoice::SRGB ||
                    (color == ColorSpaceChoice::Auto && is_integer_format(spec.format));
  info.color_space = srgb ? ColorSpace::SRGB : ColorSpace::Linear;

  Image base(w, h);
  for (size_t i = 0; i < base.texels.size(); ++i) {
    Texel t = expand(&raw[i * size_t(nc)], used);
    if (srgb)
      for (int c = 0; c < 3; ++c) t[c] = srgb_to_linear(t[c]);
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(t[c])) t[c] = 0.0f;  // a NaN or Inf texel would poison every average over it
    base.texels[i] = t;
  }
  return std::make_shared<const Texture>(std::move(base), std::move(info));
}

}  // namespace tt
