tt_library(tt_texture_core
  SOURCES cache_lines.cpp color_space.cpp footprint.cpp simd_path.cpp texel_format.cpp texel_layout.cpp wrap.cpp
  PUBLIC glm::glm TBB::tbb)
# Whether this build holds the x86 kernels of texture/filters/simd (simd_path.cpp reports them only then).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(tt_texture_core PRIVATE TT_X86_KERNELS=1)
endif()
