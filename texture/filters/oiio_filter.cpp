#include "texture/filters/oiio_filter.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include "texture/core/error.h"

namespace tt {

struct OiioFilter::State {
  std::string file;
  OIIO::TextureSystem* ts = nullptr;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  OIIO::TextureOpt opt;
};

namespace {

OIIO::TextureOpt::Wrap to_oiio(Wrap w) {
  switch (w) {
    case Wrap::Repeat: return OIIO::TextureOpt::WrapPeriodic;
    case Wrap::Clamp: return OIIO::TextureOpt::WrapClamp;
    case Wrap::Mirror: return OIIO::TextureOpt::WrapMirror;
    case Wrap::Black: return OIIO::TextureOpt::WrapBlack;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

std::string temporary_texture_path() {
  static std::atomic<int> counter{0};
  auto dir = std::filesystem::temp_directory_path();
  return (dir / ("tt-oiio-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".exr")).string();
}

// Writes level 0 as a tiled, MIP-mapped float EXR with OIIO's make_texture; returns the bytes of all levels.
size_t write_oiio_texture(const Image& base, const std::string& path) {
  OIIO::ImageSpec spec(base.width, base.height, 4, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec, const_cast<Texel*>(base.texels.data()));  // wraps, does not copy
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  config.set_format(OIIO::TypeDesc::FLOAT);
  config.attribute("maketx:filtername", "box");
  config.attribute("wrapmodes", "periodic,periodic");
  config.attribute("maketx:fixnan", "none");
  std::stringstream log;
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, buf, path, config, &log))
    throw Error("oiio filter: make_texture failed for " + path + ": " + OIIO::geterror() + log.str());
  size_t bytes = 0;
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw Error("oiio filter: cannot reopen " + path + ": " + OIIO::geterror());
  for (int level = 0; in->seek_subimage(0, level); ++level) bytes += size_t(in->spec().image_bytes());
  return bytes;
}

}  // namespace

OiioFilter::OiioFilter(TexturePtr tex, const FilterOptions& opt, Mode mode)
    : tex_(std::move(tex)), opt_(opt), mode_(mode), state_(std::make_unique<State>()) {
  state_->file = temporary_texture_path();
  bytes_ = write_oiio_texture(tex_->base(), state_->file);
  state_->ts = OIIO::TextureSystem::create(/*shared=*/false);
  // Large enough that the whole pyramid stays resident: we compare filtering, not disk I/O.
  state_->ts->attribute("max_memory_MB", float(std::max<size_t>(256, 2 * bytes_ / (1024 * 1024))));
  state_->ts->attribute("autotile", 0);
  state_->handle = state_->ts->get_texture_handle(OIIO::ustring(state_->file));
  if (!state_->handle) throw Error("oiio filter: TextureSystem cannot open " + state_->file);
  OIIO::TextureOpt& o = state_->opt;
  o.swrap = to_oiio(opt.wrap.u);
  o.twrap = to_oiio(opt.wrap.v);
  o.interpmode = OIIO::TextureOpt::InterpBilinear;
  o.mipmode = mode == Mode::Aniso ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeTrilinear;
  o.anisotropic = opt.max_aniso;
}

OiioFilter::~OiioFilter() {
  if (state_->ts) OIIO::TextureSystem::destroy(state_->ts);
  std::error_code ec;
  std::filesystem::remove(state_->file, ec);
}

Texel OiioFilter::lookup(const Footprint& fp, LookupStats* stats) const {
  // OIIO is given what our filters see after their own guards: a reduced coordinate, and for a NaN or
  // infinite J a footprint wider than the texture (the average), so both answer the same question.
  float s = float(reduce_coordinate(fp.uv.x, opt_.wrap.u)), t = float(reduce_coordinate(fp.uv.y, opt_.wrap.v));
  glm::dvec2 dx = fp.dx, dy = fp.dy;
  if (!std::isfinite(dx.x + dx.y + dy.x + dy.y)) dx = {4.0, 0.0}, dy = {0.0, 4.0};
  auto clampd = [](double d) { return float(std::clamp(d, -1e6, 1e6)); };
  OIIO::TextureOpt o = state_->opt;  // TextureOpt is mutated by the lookup
  float rgba[4] = {0, 0, 0, 0};
  auto* thread_info = state_->ts->get_perthread_info();
  state_->ts->texture(state_->handle, thread_info, o, s, t, clampd(dx.x), clampd(dx.y), clampd(dy.x), clampd(dy.y), 4,
                      rgba);
  (void)stats;  // OIIO reports neither its levels nor its texel reads: lod stays NaN, levels empty
  Texel out(rgba[0], rgba[1], rgba[2], rgba[3]);
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(out[c])) out[c] = 0.0f;
  return out;
}

}  // namespace tt
