#pragma once
// A lookup in counting mode: the filter's own lookup, run while a CacheLineCounter watches every texel and
// table-node read, so LookupStats gets `reads` and `cache_lines` (distinct 64-byte lines) besides what the
// filter reports itself. Filters that read through something else (OIIO) leave both at -1.
#include "texture/core/cache_lines.h"
#include "texture/filters/filter.h"

namespace tt {

inline Texel counted_lookup(const TextureFilter& filter, const Footprint& fp, LookupStats& stats) {
  if (!filter.counts_reads()) return filter.lookup(fp, &stats);
  CacheLineCounter counter;
  const Texel c = filter.lookup(fp, &stats);
  stats.reads = counter.reads();
  stats.cache_lines = counter.distinct();
  return c;
}

}  // namespace tt
