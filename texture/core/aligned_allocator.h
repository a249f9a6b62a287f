#pragma once
// An allocator that starts every array on a 64-byte cache-line boundary. Texel storage uses it so that a
// cache line holds whole texels in a fixed pattern (4 texels of a row, or a 2 x 2 block when tiled); with
// malloc's 16-byte alignment every line would straddle two texel groups and the layouts' counts would depend
// on where the allocation happened to land.
#include <cstddef>
#include <new>

#include "texture/core/cache_lines.h"

namespace tt {

template <class T>
struct CacheAlignedAllocator {
  using value_type = T;
  CacheAlignedAllocator() = default;
  template <class U>
  CacheAlignedAllocator(const CacheAlignedAllocator<U>&) {}

  T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kCacheLineBytes))); }
  void deallocate(T* p, size_t) { ::operator delete(p, std::align_val_t(kCacheLineBytes)); }
  template <class U>
  bool operator==(const CacheAlignedAllocator<U>&) const {
    return true;
  }
};

}  // namespace tt
