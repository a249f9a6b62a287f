# libFuzzer targets (configure with -DTT_FUZZ=ON and clang; scripts/fuzz.sh drives them). The whole tree
# is then compiled with -fsanitize=fuzzer-no-link,address,undefined (set in the top CMakeLists.txt) so
# coverage reaches into the libraries; only these executables link the fuzzer's main.
foreach(target fuzz_scene fuzz_image fuzz_lookup)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE tracer_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_lookup PRIVATE tt_cli)  # the `lookup` command's line parser (cli/footprint_parse.h)
