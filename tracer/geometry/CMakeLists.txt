# No contraction: the lane kernels (tracer/packets) repeat the one-ray code here bit for bit.
tt_library(tt_tracer_geometry NO_CONTRACT
  SOURCES camera.cpp embree_scene.cpp shapes_analytic.cpp specular.cpp surface_hit.cpp
  PUBLIC tt_tracer_scene tt_tracer_packets embree)
