# The `tracer` command: option parsing (CLI11, linked here alone), progress, interrupts, heatmaps and one
# file a subcommand. tt_cli holds all but main.cpp, so the tests can reach its parts.
tt_library(tt_cli
  SOURCES cmd_compare.cpp cmd_filters.cpp cmd_footprint.cpp cmd_lookup.cpp cmd_merge.cpp cmd_render.cpp
          cmd_texinfo.cpp footprint_parse.cpp heatmap.cpp interrupt.cpp progress.cpp resolution.cpp
          filter_options_cli.cpp texture_options.cpp
  PUBLIC tracer_core CLI11::CLI11 PRIVATE OpenImageIO::OpenImageIO)
# The heavy third-party headers every subcommand includes, parsed once. The files that include none of
# them skip it: loading the header costs them more than they take to compile.
target_precompile_headers(tt_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <OpenImageIO/imageio.h>)
set_source_files_properties(footprint_parse.cpp heatmap.cpp interrupt.cpp progress.cpp resolution.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

add_executable(tracer main.cpp)
target_link_libraries(tracer PRIVATE tt_cli)
target_precompile_headers(tracer REUSE_FROM tt_cli)
