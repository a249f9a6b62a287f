#pragma once
// Counting mode: the distinct 64-byte cache lines one lookup touches.
//
// Every texel read goes through Image::fetch (and every summed-area node through PrefixTable::node), which
// calls note_read(address). While no CacheLineCounter is alive on the thread, note_read is one load of a
// thread-local pointer and a never-taken branch: no argument to thread through the filters, no second code
// path to keep equal to the first. A counter records the line index of each read; distinct() sorts and
// de-duplicates, so a lookup that reads the same line four times counts it once.
//
// The count is an upper bound on the misses a cold cache takes for the lookup and a measure of the memory
// traffic a layout causes; real misses (which depend on what earlier lookups left behind) are measured with
// cachegrind by bench/cache_measure.sh.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tt {

inline constexpr size_t kCacheLineBytes = 64;

class CacheLineCounter;

namespace detail {
inline thread_local CacheLineCounter* active_counter = nullptr;
}

class CacheLineCounter {
 public:
  // Starts counting on this thread; counters nest (the inner one counts, the outer resumes afterwards).
  CacheLineCounter() : outer_(detail::active_counter) { detail::active_counter = this; }
  ~CacheLineCounter() { detail::active_counter = outer_; }
  CacheLineCounter(const CacheLineCounter&) = delete;
  CacheLineCounter& operator=(const CacheLineCounter&) = delete;

  void record(const void* p, size_t bytes) {
    const auto a = reinterpret_cast<uintptr_t>(p);
    for (uintptr_t line = a / kCacheLineBytes; line <= (a + bytes - 1) / kCacheLineBytes; ++line)
      lines_.push_back(line);
  }
  long long reads() const { return reads_; }
  void count_read() { ++reads_; }
  long long distinct();  // distinct lines recorded so far

 private:
  CacheLineCounter* outer_;
  std::vector<uintptr_t> lines_;
  long long reads_ = 0;
};

// Called on every texel or table-node read with its address and size.
inline void note_read(const void* p, size_t bytes) {
  if (CacheLineCounter* c = detail::active_counter) [[unlikely]] {
    c->count_read();
    c->record(p, bytes);
  }
}

}  // namespace tt
