# Test suites, one executable per folder, every GoogleTest case registered with ctest.
include(GoogleTest)

function(tt_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TT_TRACER_EXE="$<TARGET_FILE:tracer>"
                                             TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # GoogleTest and nlohmann-json, which most test files include, parsed once a suite.
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

tt_test_suite(texture_tests texture texture OpenImageIO::OpenImageIO)
# The single lookups' fast reads come in two builds too (texture/basic_filters.h, FastLevels; the AVX2 one
# where the CPU has it): the tests that hold them to the general path's bits run again on the baseline one.
if(TARGET texture_tests)
  gtest_discover_tests(texture_tests TEST_PREFIX "scalar:" TEST_FILTER "Trilinear.*:Bilinear.*:Aniso.*:TexelLayout.*"
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT TT_SIMD=scalar)
endif()
tt_test_suite(tracer_tests tracer tracer_core)
# The packet path's lane kernels come in three builds (tracer/lane_kernels.h) and a run takes the widest
# the CPU has: its bit-for-bit tests run again under each narrower one (they skip where the CPU lacks it).
if(TARGET tracer_tests)
  foreach(path scalar avx2)
    gtest_discover_tests(tracer_tests TEST_PREFIX "${path}:" TEST_FILTER "RayLanes.*:PacketRender.*"
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT TT_SIMD=${path})
  endforeach()
endif()
tt_test_suite(cli_tests cli texture OpenImageIO::OpenImageIO)
if(TARGET cli_tests)
  add_dependencies(cli_tests tracer)
endif()

# The scale-out layer's Python tests (bench venv).
if(TT_BENCH)
  add_subdirectory(bench)
endif()
