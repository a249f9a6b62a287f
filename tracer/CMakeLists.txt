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
