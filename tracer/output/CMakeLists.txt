tt_library(tt_tracer_output SOURCES image_metrics.cpp image_output.cpp pixel_window.cpp
  PUBLIC tt_texture_core PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
