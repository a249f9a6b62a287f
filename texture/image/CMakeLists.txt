tt_library(tt_texture_image
  SOURCES checkerboard.cpp declared_sizes.cpp generated_images.cpp image.cpp
  PUBLIC tt_texture_core PRIVATE OpenImageIO::OpenImageIO)
