#pragma once
// A filter's batched lookups with their decisions made once: which SIMD kernel runs, and the levels or
// table it reads. TextureFilter::batch_plan makes one for a SIMD path where the filter has a kernel for
// it; every plan keeps the contract of texture/batch/batch_lookup.h (lookup's results, bit for bit but
// for sat's stated bound). A plan reads its filter's structures and must not outlive the filter; like
// the filter, it is only read, so one plan serves any number of threads.
#include <cstddef>
#include <span>

#include "texture/core/footprint.h"
#include "texture/core/simd_path.h"
#include "texture/image/image.h"

namespace tt {

class TextureFilter;

class BatchPlan {
 public:
  virtual ~BatchPlan() = default;
  // out[i] for fps[i]; the caller has checked that the sizes are equal.
  virtual void run(std::span<const Footprint> fps, std::span<Texel> out) const = 0;
  // The same for n footprints held field by field. The default gathers them into whole footprints a
  // chunk at a time; a kernel that reads the fields in place overrides it.
  virtual void run(const FootprintColumns& fps, size_t n, std::span<Texel> out) const;
};

// What TextureFilter::lookup_batch and BatchLookup both run: out[i] = filter.lookup(fps[i]) through `plan`
// when there is one, else one lookup at a time. Error unless out has room for exactly the footprints.
void run_batch(const TextureFilter& filter, const BatchPlan* plan, std::span<const Footprint> fps,
               std::span<Texel> out);
void run_batch(const TextureFilter& filter, const BatchPlan* plan, const FootprintColumns& fps, size_t n,
               std::span<Texel> out);
// Error unless this CPU and build have `path`.
void require_simd_path(SimdPath path);

}  // namespace tt
