#pragma once
// What each structure built from a texture holds: its images and bytes. `texinfo` prints this and the
// benchmark divides by the base to get memory ratios (pyramid ~ 4/3, rip-map ~ 4, SAT = texels x width).
#include <cstddef>
#include <string>
#include <vector>

#include "texture/filters/filter.h"
#include "texture/prefilter/texture.h"

namespace tt {

struct StructureInfo {
  std::string name;  // "base", "pyramid", ...
  size_t bytes = 0;
  size_t texels = 0;                        // entries held (texels or table cells), all images
  std::string element;                      // storage of one entry, e.g. "float32 x 4"
  std::vector<std::pair<int, int>> images;  // width x height of each image, in order
  double build_ms = 0.0;                    // wall time to build it (0 for the base, which is loaded)
  size_t entry_bytes = 0;                   // bytes of one entry (a texel in the structure's format)
};

// Builds (or reuses) every structure of `tex` as the filters would with `opt` (its mip filter, wrap,
// texel layout and texel format) and describes it. The texel format applies to the pyramid and the
// rip-map only: the base is float32 and the tables keep their own entries, whatever `opt` says.
std::vector<StructureInfo> describe_structures(const Texture& tex, const FilterOptions& opt = {});

}  // namespace tt
