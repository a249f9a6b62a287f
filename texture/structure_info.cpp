#include "texture/structure_info.h"

namespace tt {

std::vector<StructureInfo> describe_structures(const Texture& tex, const FilterOptions& opt) {
  std::vector<StructureInfo> out;
  const Image& base = tex.base();
  out.push_back({"base", base.bytes(), base.texel_count(), "float32 x 4", {{base.width, base.height}}});

  const MipPyramid& mip = tex.pyramid(opt.mip_filter, opt.wrap);
  StructureInfo p{"pyramid", mip.bytes(), mip.texel_count(), "float32 x 4", {}, mip.build_ms()};
  for (int i = 0; i < mip.levels(); ++i) p.images.emplace_back(mip.level(i).width, mip.level(i).height);
  out.push_back(std::move(p));
  return out;
}

}  // namespace tt
