# Micro-benchmarks (Google Benchmark): one executable per file.
foreach(name batch_bench filters_bench footprint_bench latency_bench layout_bench render_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tracer_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The oblique-view picture and error-table tool of docs/filters.md (not a benchmark: plain main).
add_executable(oblique_view oblique_view.cpp)
target_include_directories(oblique_view PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(oblique_view PRIVATE texture OpenImageIO::OpenImageIO TBB::tbb)
