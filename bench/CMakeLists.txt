# Micro-benchmarks (Google Benchmark): one executable per bench/*_bench.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tracer_core benchmark::benchmark)
endforeach()

# The oblique-view picture and error-table tool of docs/filters.md (not a benchmark: plain main).
add_executable(oblique_view oblique_view.cpp)
target_include_directories(oblique_view PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(oblique_view PRIVATE texture OpenImageIO::OpenImageIO TBB::tbb)
