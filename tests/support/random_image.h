#pragma once
// Deterministic test images.
#include <random>

#include "texture/image/image.h"

namespace tt::test {

// Texels uniform in [0, 1) per channel from a fixed seed.
inline Image random_image(int w, int h, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image img(w, h);
  for (Texel& t : img.texels) t = Texel(u(rng), u(rng), u(rng), u(rng));
  return img;
}

}  // namespace tt::test
