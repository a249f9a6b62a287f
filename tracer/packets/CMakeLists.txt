# The lane kernels (lane_kernels.h): one source (lane_kernels.inc) built for baseline x86-64, for AVX2 and
# for AVX-512, picked at run time. They round exactly like the one-ray code they repeat: no fused
# multiply-add; without errno and trapping math, sqrt and selects stay vector code (neither changes a value).
tt_library(tt_tracer_packets NO_CONTRACT
  SOURCES lane_kernels.cpp lane_kernels_avx2.cpp lane_kernels_avx512.cpp ray_lanes.cpp
  PUBLIC tt_texture_core)
target_compile_options(tt_tracer_packets PRIVATE -fno-math-errno -fno-trapping-math)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(lane_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(lane_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2")
  set_source_files_properties(lane_kernels.cpp PROPERTIES COMPILE_DEFINITIONS TT_X86_LANES=1)
endif()  # elsewhere the avx2 and avx512 files are more baseline builds, never picked
