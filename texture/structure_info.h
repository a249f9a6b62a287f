#pragma once
// What each structure built from a texture holds: its images and bytes. `texinfo` prints this and the
// benchmark divides by the base to get memory ratios (pyramid ~ 4/3, rip-map ~ 4, SAT = texels x width).
#include <cstddef>
#include <string>
#include <vector>

#include "texture/texture.h"

namespace tt {

struct StructureInfo {
  std::string name;                           // "base", "pyramid", ...
  size_t bytes = 0;
  size_t texels = 0;                          // entries held (texels or table cells), all images
  std::string element;                        // storage of one entry, e.g. "float32 x 4"
  std::vector<std::pair<int, int>> images;    // width x height of each image, in order
};

// Builds (or reuses) every structure of `tex` and describes it.
std::vector<StructureInfo> describe_structures(const Texture& tex);

}  // namespace tt
