// The lane kernels for AVX2 (four doubles a vector). Built with -mavx2 and no contraction
// (tracer/CMakeLists.txt); reached only through kernels(), after the CPU check. Nothing here but the
// kernels and the always-inline helpers of lane_math.h, so no AVX2 copy of shared code exists.
#include "tracer/packets/lane_kernels.h"
#include "tracer/packets/lane_math.h"

#include <type_traits>

namespace {
#include "tracer/packets/lane_kernels.inc"
}  // namespace

namespace tt::lanes {

const Kernels kAvx2Kernels = {pinhole, frame, footprints, TT_LANE_JITTER};

}  // namespace tt::lanes
