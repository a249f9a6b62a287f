#include "texture/core/simd_path.h"

#include <cstdlib>
#include <string>

#include "texture/core/error.h"

namespace tt {
namespace {

// TT_X86_KERNELS: this build holds the AVX2 and AVX-512 translation units (texture/CMakeLists.txt).
bool cpu_reports(SimdPath path) {
#if TT_X86_KERNELS
  switch (path) {
    case SimdPath::Scalar: return true;
    case SimdPath::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdPath::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  }
  return false;
#else
  return path == SimdPath::Scalar;
#endif
}

SimdPath detect() {
  const char* env = std::getenv("TT_SIMD");
  if (env && *env) {
    const auto p = parse_simd_path(env);
    if (!p) throw Error("TT_SIMD='" + std::string(env) + "': expected scalar, avx2 or avx512");
    if (!simd_path_supported(*p))
      throw Error("TT_SIMD='" + std::string(env) + "': this CPU (or this build) has no " + std::string(to_string(*p)) +
                  " kernels; expected one of scalar" + (simd_path_supported(SimdPath::Avx2) ? ", avx2" : ""));
    return *p;
  }
  for (SimdPath p : {SimdPath::Avx512, SimdPath::Avx2})
    if (simd_path_supported(p)) return p;
  return SimdPath::Scalar;
}

}  // namespace

std::string_view to_string(SimdPath path) {
  switch (path) {
    case SimdPath::Scalar: return "scalar";
    case SimdPath::Avx2: return "avx2";
    case SimdPath::Avx512: return "avx512";
  }
  return "";
}

std::optional<SimdPath> parse_simd_path(std::string_view name) {
  for (SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

bool simd_path_supported(SimdPath path) { return cpu_reports(path); }

SimdPath active_simd_path() {
  static const SimdPath path = detect();
  return path;
}

}  // namespace tt
