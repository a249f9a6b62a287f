#include "texture/filters/filter.h"

#include <string>

#include "texture/core/error.h"

namespace tt {
namespace {

void require_sizes(size_t footprints, size_t room) {
  if (room != footprints)
    throw Error("lookup_batch: " + std::to_string(footprints) + " footprints but room for " + std::to_string(room) +
                " results (expected equal sizes)");
}

}  // namespace

void require_simd_path(SimdPath path) {
  if (!simd_path_supported(path))
    throw Error("lookup_batch: SIMD path '" + std::string(to_string(path)) + "' is not supported by this CPU or build");
}

void run_batch(const TextureFilter& filter, const BatchPlan* plan, std::span<const Footprint> fps,
               std::span<Texel> out) {
  require_sizes(fps.size(), out.size());
  if (fps.empty()) return;
  if (plan) return plan->run(fps, out);
  for (size_t i = 0; i < fps.size(); ++i) out[i] = filter.lookup(fps[i], nullptr);
}

void run_batch(const TextureFilter& filter, const BatchPlan* plan, const FootprintColumns& fps, size_t n,
               std::span<Texel> out) {
  require_sizes(n, out.size());
  if (n == 0) return;
  if (plan) return plan->run(fps, n, out);
  for (size_t i = 0; i < n; ++i) out[i] = filter.lookup(fps[i], nullptr);
}

std::unique_ptr<const BatchPlan> TextureFilter::batch_plan(SimdPath) const { return nullptr; }

void TextureFilter::lookup_batch(std::span<const Footprint> fps, std::span<Texel> out, SimdPath path) const {
  require_simd_path(path);
  run_batch(*this, batch_plan(path).get(), fps, out);
}

}  // namespace tt
