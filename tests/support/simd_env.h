#pragma once
// For tests that tests/CMakeLists.txt runs again under TT_SIMD=scalar and TT_SIMD=avx2 (the narrower kernel
// builds the default run does not take), or that are run by hand under any TT_SIMD: whether it names a
// path this CPU lacks, in which case the first kernel call would throw (texture/batch/batch_lookup.h) and the
// test skips instead.
#include <cstdlib>
#include <string>

#include "texture/core/simd_path.h"

namespace tt::test {

inline bool simd_env_unsupported() {
  const char* env = std::getenv("TT_SIMD");
  if (!env || !*env) return false;
  const auto path = parse_simd_path(env);
  return path && !simd_path_supported(*path);
}

#define TT_SKIP_IF_SIMD_ENV_UNSUPPORTED() \
  if (::tt::test::simd_env_unsupported()) GTEST_SKIP() << "TT_SIMD names kernels this CPU lacks"

}  // namespace tt::test
