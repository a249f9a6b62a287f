#include "texture/filters/batch_plan.h"

#include <algorithm>
#include <array>

namespace tt {

void BatchPlan::run(const FootprintColumns& fps, size_t n, std::span<Texel> out) const {
  constexpr size_t kChunk = 64;
  std::array<Footprint, kChunk> chunk;
  for (size_t first = 0; first < n; first += kChunk) {
    const size_t m = std::min(kChunk, n - first);
    for (size_t i = 0; i < m; ++i) chunk[i] = fps[first + i];
    run(std::span<const Footprint>(chunk.data(), m), out.subspan(first, m));
  }
}

}  // namespace tt
