#include "texture/measure/structure_info.h"

#include <chrono>

#include "texture/prefilter/ripmap.h"
#include "texture/prefilter/sat_table.h"
#include "texture/prefilter/sat_tent_table.h"

namespace tt {

std::vector<StructureInfo> describe_structures(const Texture& tex, const FilterOptions& opt) {
  std::vector<StructureInfo> out;
  const Image& base = tex.base();
  out.push_back(
      {"base", base.bytes(), base.texel_count(), "float32 x 4", {{base.width, base.height}}, 0.0, kBytesPerTexel});

  const MipPyramid& mip = tex.pyramid(opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format);
  const std::string format_element = opt.texel_format == TexelFormat::Half    ? "half x 4"
                                     : opt.texel_format == TexelFormat::Srgb8 ? "srgb8 x 3 + alpha8"
                                                                              : "float32 x 4";
  const std::string level_element =
      format_element + (opt.texel_layout == TexelLayout::Tiled ? ", 8x8 tiles (Morton inside)" : "");
  const size_t level_bytes = bytes_per_texel(opt.texel_format);
  StructureInfo p{"pyramid", mip.bytes(), mip.texel_count(), level_element, {}, mip.build_ms(), level_bytes};
  for (int i = 0; i < mip.levels(); ++i) p.images.emplace_back(mip.level(i).width, mip.level(i).height);
  out.push_back(std::move(p));

  // The rip-map and the tables are owned by their filters; here they are built once more to be measured.
  auto t0 = std::chrono::steady_clock::now();
  auto ms_since = [](auto start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  const RipMap rip(base, opt.mip_filter, opt.wrap, opt.texel_layout, opt.texel_format);
  StructureInfo r{"rip-map", rip.bytes(), rip.texel_count(), level_element, {}, ms_since(t0), level_bytes};
  for (int i = 0; i < rip.levels_u(); ++i)  // 16x16, 16x8, ..., 16x1, 8x16, ..., 1x1
    for (int j = 0; j < rip.levels_v(); ++j) r.images.emplace_back(rip.image(i, j).width, rip.image(i, j).height);
  out.push_back(std::move(r));

  t0 = std::chrono::steady_clock::now();
  const SummedAreaTable sat(base);  // one table of (W+1) x (H+1) nodes
  out.push_back({"sat", sat.bytes(), sat.entries(), sat.element(), {{base.width + 1, base.height + 1}}, ms_since(t0)});
  // Four tables of (W+1) x (H+1) nodes, 8 x the base: built and timed only up to 256 MiB (2896^2 texels),
  // beyond that described from its size alone (no build time) so texinfo never needs gigabytes.
  StructureInfo tent{"sat-tent", TentTable::bytes_for(base.width, base.height),
                     TentTable::entries_for(base.width, base.height), TentTable::element(),
                     std::vector<std::pair<int, int>>(4, {base.width + 1, base.height + 1})};
  if (tent.bytes <= (size_t(256) << 20)) {
    t0 = std::chrono::steady_clock::now();
    const TentTable table(base);
    tent.build_ms = ms_since(t0);
  }
  out.push_back(std::move(tent));
  return out;
}

}  // namespace tt
