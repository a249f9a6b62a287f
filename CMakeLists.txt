cmake_minimum_required(VERSION 3.25)
project(texel_tracer VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang; see scripts/fuzz.sh)" OFF)
option(TT_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
# The sanitizer builds turn this off: the benchmarks are not tests, and the benchmark layer's Python tests
# exercise the same tracer that the Release build's `make test` already runs them against.
option(TT_BENCH "Build the benchmarks (bench/) and test the benchmark layer (tests/bench)" ON)
# Like OIIO_BUILD_TESTS: GoogleTest is needed only with this on; `make render` turns both off.
option(TT_BUILD_TESTS "Build the test suites (tests/) and register them with ctest" ON)

# Unity builds: each target's sources compiled a batch at a time as one file, so the heavy headers most
# of them include (OpenImageIO, nlohmann-json, CLI11, GoogleTest) are parsed and their inline code generated
# once a batch instead of once a file. Files with flags of their own (the SIMD kernels) stay apart.
option(TT_UNITY "Unity builds (CMAKE_UNITY_BUILD) for every target" ON)
set(CMAKE_UNITY_BUILD ${TT_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

add_compile_options(-Wall -Wextra)
if(TT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TT_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(valijson REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
if(TT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TT_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Debian's OpenImageIO config names /usr/include/opencv4 as an include directory even when OpenCV
# is not installed, which makes every consumer fail to configure. Drop it.
foreach(tgt OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${tgt} ${prop})
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv4")
      set_target_properties(${tgt} PROPERTIES ${prop} "${dirs}")
    endif()
  endforeach()
endforeach()

# Every folder of sources is a library of its own (texture/core, texture/filters, tracer/render, ...),
# with an explicit source list and the folders it uses; docs/architecture.md draws the graph.
# -ffp-contract is set per library: the scalar code the SIMD kernels repeat bit for bit is built
# without fused multiply-add, whatever -march allows.
function(tt_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_CONTRACT" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(${name} STATIC ${arg_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  if(arg_NO_CONTRACT)
    target_compile_options(${name} PRIVATE -ffp-contract=off)
  endif()
endfunction()

add_subdirectory(texture)
add_subdirectory(tracer)
add_subdirectory(cli)
if(TT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TT_BENCH)
  add_subdirectory(bench)
endif()
