#pragma once
// The peer: the same footprints through OpenImageIO's TextureSystem, so every comparison with the
// industry's texture engine is made on identical data, in one run.
//
//   oiio-trilinear  TextureOpt mipmode Trilinear, interpmode Bilinear
//   oiio-aniso      TextureOpt mipmode Aniso, interpmode Bilinear, anisotropic = max_aniso
//
// Data: our level 0 (already linear, float32 RGBA) is written by OIIO's own make_texture to a tiled
// (64 x 64), MIP-mapped float32 OpenEXR file in the temporary folder, removed when the filter is
// destroyed. OIIO builds its pyramid with its own (box) filter; the file carries linear values because
// OIIO does not linearise sRGB textures itself, so feeding it the 8-bit file would filter in sRGB.
//
// Threads: one TextureSystem per filter (not the process-wide shared one), whose file cache is sized to
// hold the whole texture, and one Perthread record per thread taken through get_perthread_info(): a
// shared system serialises on its global cache when two threads look up at once. The texture handle is
// resolved once at construction.
//
// OIIO's (s, t) are our (u, v) with the same orientation (t = 0 is the top row); its derivatives are
// ours (one pixel step), swidth = twidth = 1, no blur.
#include <memory>
#include <string>

#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

class OiioFilter final : public TextureFilter {
 public:
  enum class Mode { Trilinear, Aniso };
  OiioFilter(TexturePtr tex, const FilterOptions& opt, Mode mode);
  ~OiioFilter() override;
  OiioFilter(const OiioFilter&) = delete;
  OiioFilter& operator=(const OiioFilter&) = delete;

  Texel lookup(const Footprint& fp, LookupStats* stats) const override;
  static constexpr std::string_view name_of(Mode m) { return m == Mode::Aniso ? "oiio-aniso" : "oiio-trilinear"; }
  std::string_view name() const override { return name_of(mode_); }
  size_t bytes() const override { return bytes_; }
  bool counts_reads() const override { return false; }

 private:
  struct State;
  TexturePtr tex_;
  FilterOptions opt_;
  Mode mode_;
  size_t bytes_ = 0;
  std::unique_ptr<State> state_;  // the TextureSystem and its file; OIIO stays out of this header
};

}  // namespace tt
