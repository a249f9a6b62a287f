# Every filter behind TextureFilter (filter.h), each with its batch plan where it has a SIMD kernel, and
# the registry that names them (filter_registry.h). No contraction: the SIMD kernels repeat these
# filters' arithmetic bit for bit.
#
# The kernels (simd/): each instruction set in its own files with its own flags, so the rest of the
# library stays baseline x86-64 and picks a kernel at run time (texture/core/simd_path.h). Elsewhere than
# x86-64 they are left out and every filter takes its scalar path.
set(tt_filters_sources
  aniso_filter.cpp basic_filters.cpp batch_plan.cpp ewa_block.cpp ewa_filter.cpp filter.cpp filter_registry.cpp
  oiio_filter.cpp pyramid_kernels.cpp reference_filter.cpp ripmap_filter.cpp sample_packed.cpp sat_filter.cpp
  sat_tent_filter.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(tt_avx2 simd/trilinear_avx2.cpp simd/sat_avx2.cpp simd/ewa_block_avx2.cpp simd/fast_read_avx2.cpp)
  set(tt_avx512 simd/trilinear_avx512.cpp)
  set_source_files_properties(${tt_avx2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(${tt_avx512} PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2;-mfma")
  list(APPEND tt_filters_sources ${tt_avx2} ${tt_avx512})
endif()
tt_library(tt_texture_filters NO_CONTRACT
  SOURCES ${tt_filters_sources}
  PUBLIC tt_texture_prefilter PRIVATE OpenImageIO::OpenImageIO)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(tt_texture_filters PRIVATE TT_X86_KERNELS=1)
endif()
