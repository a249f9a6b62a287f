tt_library(tt_texture_prefilter
  SOURCES pyramid_kernel.cpp pyramid.cpp ripmap.cpp sat_table.cpp sat_tent_table.cpp texture.cpp
  PUBLIC tt_texture_image PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
