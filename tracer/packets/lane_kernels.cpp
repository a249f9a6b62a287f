// The lane kernels for baseline x86-64 (two doubles a vector), and the choice between builds.
#include "tracer/packets/lane_kernels.h"

#include "texture/core/simd_path.h"
#include "tracer/packets/lane_math.h"

#include <type_traits>

namespace {
#include "tracer/packets/lane_kernels.inc"
}  // namespace

namespace tt::lanes {

const Kernels kBaselineKernels = {pinhole, frame, footprints, TT_LANE_JITTER};

const Kernels& kernels() {
#if TT_X86_LANES
  static const Kernels& chosen = []() -> const Kernels& {
    switch (active_simd_path()) {
      case SimdPath::Avx512: return kAvx512Kernels;
      case SimdPath::Avx2: return kAvx2Kernels;
      case SimdPath::Scalar: break;
    }
    return kBaselineKernels;
  }();
  return chosen;
#else
  return kBaselineKernels;
#endif
}

}  // namespace tt::lanes
