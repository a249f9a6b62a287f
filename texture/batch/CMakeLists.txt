tt_library(tt_texture_batch NO_CONTRACT SOURCES batch_lookup.cpp PUBLIC tt_texture_filters)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(tt_texture_batch PRIVATE TT_X86_KERNELS=1)
endif()
