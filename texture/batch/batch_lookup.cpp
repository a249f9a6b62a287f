#include "texture/batch/batch_lookup.h"

namespace tt {

bool batch_has_kernel(const TextureFilter& filter, SimdPath path) {
  return simd_path_supported(path) && filter.batch_plan(path) != nullptr;
}

BatchLookup::BatchLookup(const TextureFilter& filter, SimdPath path) : filter_(&filter) {
  require_simd_path(path);
  plan_ = filter.batch_plan(path);
}

BatchLookup::~BatchLookup() = default;
BatchLookup::BatchLookup(BatchLookup&&) noexcept = default;

void BatchLookup::operator()(std::span<const Footprint> fps, std::span<Texel> out) const {
  run_batch(*filter_, plan_.get(), fps, out);
}

void BatchLookup::operator()(const FootprintColumns& fps, size_t n, std::span<Texel> out) const {
  run_batch(*filter_, plan_.get(), fps, n, out);
}

}  // namespace tt
