#include "texture/batch/batch_lookup.h"

#include <string>

#include "texture/core/error.h"

namespace tt {

bool batch_has_kernel(const TextureFilter& filter, SimdPath path) {
  return simd_path_supported(path) && filter.batch_plan(path) != nullptr;
}

BatchLookup::BatchLookup(const TextureFilter& filter, SimdPath path) : filter_(&filter) {
  if (!simd_path_supported(path))
    throw Error("lookup_batch: SIMD path '" + std::string(to_string(path)) + "' is not supported by this CPU or build");
  plan_ = filter.batch_plan(path);
}

BatchLookup::~BatchLookup() = default;
BatchLookup::BatchLookup(BatchLookup&&) noexcept = default;

void BatchLookup::operator()(std::span<const Footprint> fps, std::span<Texel> out) const {
  if (out.size() != fps.size())
    throw Error("lookup_batch: " + std::to_string(fps.size()) + " footprints but room for " +
                std::to_string(out.size()) + " results (expected equal sizes)");
  if (fps.empty()) return;
  if (plan_) return plan_->run(fps, out);
  for (size_t i = 0; i < fps.size(); ++i) out[i] = filter_->lookup(fps[i], nullptr);
}

void BatchLookup::operator()(const FootprintColumns& fps, size_t n, std::span<Texel> out) const {
  if (out.size() != n)
    throw Error("lookup_batch: " + std::to_string(n) + " footprints but room for " + std::to_string(out.size()) +
                " results (expected equal sizes)");
  if (n == 0) return;
  if (plan_) return plan_->run(fps, n, out);
  for (size_t i = 0; i < n; ++i) out[i] = filter_->lookup(fps[i], nullptr);
}

}  // namespace tt
