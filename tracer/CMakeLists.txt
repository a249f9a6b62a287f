# The renderer library (everything but the command line) and the `tracer` command.
file(GLOB tracer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(REMOVE_ITEM tracer_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${command_sources})

add_library(tracer_core STATIC ${tracer_sources})
target_include_directories(tracer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tracer_core PUBLIC texture embree TBB::tbb OpenImageIO::OpenImageIO OpenEXR::OpenEXR
                      nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
target_compile_definitions(tracer_core PUBLIC TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tracer main.cpp ${command_sources})
target_link_libraries(tracer PRIVATE tracer_core CLI11::CLI11)
# The heavy third-party headers every command includes, parsed once (compile time is most of CI's; no file
# of this target has options of its own, so one header serves them all).
target_precompile_headers(tracer PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <OpenImageIO/imageio.h>)

# The scene schema, embedded at build time (docs/scene.schema.json is the one source of truth).
set(tt_schema_header ${CMAKE_CURRENT_BINARY_DIR}/generated/tracer/scene_schema_text.h)
add_custom_command(OUTPUT ${tt_schema_header}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/docs/scene.schema.json -DOUT=${tt_schema_header}
          -DNAME=kSceneSchema -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/scene.schema.json ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding docs/scene.schema.json")
target_sources(tracer_core PRIVATE ${tt_schema_header})
target_include_directories(tracer_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tracer_core PRIVATE valijson)

# The packet path's lane kernels (tracer/lane_kernels.h): the same source built for baseline x86-64, for
# AVX2 and for AVX-512 (the set texture/batch_lookup.h checks for), picked at run time. They must round exactly like the one-ray code they repeat: no fused
# multiply-add (also under TT_NATIVE); without errno and trapping math, sqrt and selects stay vector code
# (neither changes a value).
set(tt_lane_flags "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lane_kernels.cpp PROPERTIES COMPILE_OPTIONS "${tt_lane_flags}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lane_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;${tt_lane_flags}")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lane_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mavx2;${tt_lane_flags}")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lane_kernels.cpp PROPERTIES COMPILE_DEFINITIONS TT_X86_LANES=1)
endif()  # elsewhere the avx2 and avx512 files are more baseline builds, never picked
# The one-ray code the kernels repeat, and the shading both paths share: no contraction there either.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/camera.cpp ${CMAKE_CURRENT_SOURCE_DIR}/embree_scene.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/surface_hit.cpp ${CMAKE_CURRENT_SOURCE_DIR}/integrator.cpp ${CMAKE_CURRENT_SOURCE_DIR}/integrator_stream.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/ray_lanes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
