# The texture library: storage, colour, wrap, pyramids, tables and every filter. No Embree here.
file(GLOB texture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(texture STATIC ${texture_sources})
target_include_directories(texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texture PUBLIC glm::glm TBB::tbb PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)

# The batched lookups' SIMD kernels (texture/batch_lookup.h): each instruction set in its own files with
# its own flags, the rest of the library stays baseline x86-64 and picks a kernel at run time.
# -ffp-contract=off: the kernels must round like the scalar path (no fused multiply-add).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(tt_simd_avx2 ${CMAKE_CURRENT_SOURCE_DIR}/simd/trilinear_avx2.cpp ${CMAKE_CURRENT_SOURCE_DIR}/simd/sat_avx2.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/simd/ewa_block_avx2.cpp ${CMAKE_CURRENT_SOURCE_DIR}/simd/fast_read_avx2.cpp)
  set(tt_simd_avx512 ${CMAKE_CURRENT_SOURCE_DIR}/simd/trilinear_avx512.cpp)
  target_sources(texture PRIVATE ${tt_simd_avx2} ${tt_simd_avx512})
  set_source_files_properties(${tt_simd_avx2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(${tt_simd_avx512} PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2;-mfma;-ffp-contract=off")
  target_compile_definitions(texture PRIVATE TT_X86_KERNELS=1)
endif()
# EWA's scalar block kernel is the specification its AVX2 one matches bit for bit: no contraction either.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ewa_block.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# Trilinear's scalar lod (lod.h, log2_normal) is the specification the batch kernels match: the same.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/basic_filters.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
