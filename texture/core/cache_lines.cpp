#include "texture/core/cache_lines.h"

#include <algorithm>

namespace tt {

long long CacheLineCounter::distinct() {
  std::sort(lines_.begin(), lines_.end());
  lines_.erase(std::unique(lines_.begin(), lines_.end()), lines_.end());
  return (long long)lines_.size();
}

}  // namespace tt
