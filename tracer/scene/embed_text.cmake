# Turns a text file into a C++ header holding it as a raw string literal, so the executable carries the
# file (the scene schema) instead of reading the source tree at run time.
# Usage: cmake -DIN=<file> -DOUT=<header> -DNAME=<identifier> -P embed_text.cmake
file(READ "${IN}" content)
string(FIND "${content}" ")tt_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )tt_embed\"")
endif()
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by tracer/scene/embed_text.cmake. Do not edit.\n#pragma once\n\nnamespace tt::embedded {\ninline constexpr const char ${NAME}[] = R\"tt_embed(${content})tt_embed\";\n}  // namespace tt::embedded\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
