#include "texture/image.h"

#include <glm/common.hpp>

namespace tt {

TexelRange texel_range(const Image& image) {
  TexelRange r;
  if (image.texels.empty()) return r;
  r.min = r.max = image.texels.front();
  for (const Texel& t : image.texels) {
    r.min = glm::min(r.min, t);
    r.max = glm::max(r.max, t);
  }
  return r;
}

glm::dvec4 texel_mean(const Image& image) {
  glm::dvec4 sum(0.0);
  for (const Texel& t : image.texels) sum += glm::dvec4(t);
  return image.texels.empty() ? sum : sum / double(image.texels.size());
}

}  // namespace tt
