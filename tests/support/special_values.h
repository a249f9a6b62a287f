#pragma once
// The IEEE special values the degenerate-footprint tests feed to the filters.
#include <limits>

namespace tt::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace tt::test
