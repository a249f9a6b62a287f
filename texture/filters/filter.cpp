#include "texture/filters/filter.h"

#include <string>

#include "texture/core/error.h"

namespace tt {

std::unique_ptr<const BatchPlan> TextureFilter::batch_plan(SimdPath) const { return nullptr; }

void TextureFilter::lookup_batch(std::span<const Footprint> fps, std::span<Texel> out, SimdPath path) const {
  if (!simd_path_supported(path))
    throw Error("lookup_batch: SIMD path '" + std::string(to_string(path)) + "' is not supported by this CPU or build");
  if (out.size() != fps.size())
    throw Error("lookup_batch: " + std::to_string(fps.size()) + " footprints but room for " +
                std::to_string(out.size()) + " results (expected equal sizes)");
  if (fps.empty()) return;
  if (const auto plan = batch_plan(path)) return plan->run(fps, out);
  for (size_t i = 0; i < fps.size(); ++i) out[i] = lookup(fps[i], nullptr);
}

}  // namespace tt
