# The texture library, usable without the renderer. Each folder is a library; each uses only those
# listed before it (docs/architecture.md):
#   core       footprints, wrap modes, texel formats and layouts, colour, the SIMD path in use
#   image      texel storage, file decoding and its size checks, generated images
#   prefilter  what is built from an image before lookups: MIP pyramids, rip-maps, summed-area tables
#   filters    every filter behind TextureFilter, its SIMD kernels (filters/simd), and the registry
#   batch      many footprints at once through the SIMD kernels
#   measure    what a lookup reads (counting mode) and what each structure costs in memory
# `texture` is all of them.
foreach(part core image prefilter filters batch measure)
  add_subdirectory(${part})
endforeach()

add_library(texture INTERFACE)
target_link_libraries(texture INTERFACE tt_texture_measure tt_texture_batch tt_texture_filters tt_texture_prefilter
                      tt_texture_image tt_texture_core)
