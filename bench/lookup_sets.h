#pragma once
// The lookup benchmarks' texture and footprint sets (the definitions of bench/filters_bench.cpp's header
// comment): a 1024^2 white-noise texture, repeat wrap, and
//   plane      the receding plane of bench/oblique_plane.h (256 x 160 view), in scan order;
//   shuffled   the same footprints in a fixed random order;
//   isotropic  random uv, square footprints 0.5 .. 32 texels wide (log-uniform).
// Same seeds as filters_bench, so a row here and a row there measure the same lookups.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "bench/oblique_plane.h"
#include "texture/filters/filter_registry.h"
#include "texture/prefilter/texture.h"

namespace tt::bench {

inline constexpr int kSetTexture = 1024;

// size^2 texels of white noise in [0, 1) (RGB; alpha 1), the same texels for the same size and seed.
inline TexturePtr make_white_noise(int size, unsigned seed = 42) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image img(size, size);
  for (Texel& t : img.texels) t = Texel(u(rng), u(rng), u(rng), 1.0f);
  return make_texture(std::move(img), "white noise " + std::to_string(size) + "^2");
}

// The filter `name` on `tex` with a layout and storage, built on first use and kept (pyramids, rip-maps and
// tables are not part of a lookup's cost); safe to call from benchmark threads.
inline const TextureFilter& cached_filter(const TexturePtr& tex, const std::string& name, TexelLayout layout,
                                          TexelFormat format) {
  static std::map<std::tuple<const Texture*, std::string, TexelLayout, TexelFormat>, std::unique_ptr<TextureFilter>>
      made;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto& f = made[{tex.get(), name, layout, format}];
  if (!f) {
    FilterOptions opt;
    opt.texel_layout = layout;
    opt.texel_format = format;
    f = make_filter(name, tex, opt);
  }
  return *f;
}

inline TexturePtr white_noise_texture() {
  static const TexturePtr tex = make_white_noise(kSetTexture);
  return tex;
}

inline const std::vector<Footprint>& lookup_set(const std::string& set) {
  static const std::vector<Footprint> plane = ObliqueView{}.scan();
  static const std::vector<Footprint> shuffled = [] {
    std::vector<Footprint> s = plane;
    std::shuffle(s.begin(), s.end(), std::mt19937(9));
    return s;
  }();
  static const std::vector<Footprint> isotropic = [] {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Footprint> s(plane.size());
    for (Footprint& fp : s) {
      const double w = 0.5 * std::pow(64.0, u(rng)) / kSetTexture;
      fp = {{u(rng), u(rng)}, {w, 0.0}, {0.0, w}};
    }
    return s;
  }();
  return set == "plane" ? plane : set == "shuffled" ? shuffled : isotropic;
}

}  // namespace tt::bench
