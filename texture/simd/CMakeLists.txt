# The SIMD kernels: each instruction set in its own files with its own flags, so the rest of the library
# stays baseline x86-64 and picks a kernel at run time (texture/core/simd_path.h). No contraction: the
# kernels round like the scalar code they repeat, fused multiply-add available or not.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(tt_avx2 trilinear_avx2.cpp sat_avx2.cpp ewa_block_avx2.cpp fast_read_avx2.cpp)
  set(tt_avx512 trilinear_avx512.cpp)
  tt_library(tt_texture_simd NO_CONTRACT SOURCES ${tt_avx2} ${tt_avx512} PUBLIC tt_texture_core)
  set_source_files_properties(${tt_avx2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(${tt_avx512} PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2;-mfma")
else()
  add_library(tt_texture_simd INTERFACE)  # no kernels: every caller takes its scalar path
  target_link_libraries(tt_texture_simd INTERFACE tt_texture_core)
endif()
