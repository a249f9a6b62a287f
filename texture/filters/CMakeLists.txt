# Every filter behind TextureFilter (filter.h), each with its batch plan where it has a SIMD kernel, and
# the registry that names them (filter_registry.h). No contraction: the SIMD kernels repeat these
# filters' arithmetic bit for bit.
tt_library(tt_texture_filters NO_CONTRACT
  SOURCES aniso_filter.cpp basic_filters.cpp batch_plan.cpp ewa_block.cpp ewa_filter.cpp filter.cpp filter_registry.cpp
          oiio_filter.cpp pyramid_kernels.cpp reference_filter.cpp ripmap_filter.cpp sample_packed.cpp sat_filter.cpp
          sat_tent_filter.cpp
  PUBLIC tt_texture_prefilter tt_texture_simd PRIVATE OpenImageIO::OpenImageIO)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(tt_texture_filters PRIVATE TT_X86_KERNELS=1)
endif()
