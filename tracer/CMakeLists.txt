# The renderer, everything but the command line. Each folder is a library (docs/architecture.md):
#   scene      the scene description, its JSON format and schema, the OBJ and glTF importers
#   geometry   rays and hits, analytic shapes, the camera, the Embree scene (one ray or a packet)
#   packets    rays and hits held lane by lane and the lane kernels that process them (geometry's ray and
#              hit types, headers only)
#   footprint  ray cones and the texture lookup at a hit
#   output     images, their files and metrics
#   render     the integrator, pixel sampling, the frame loop, references
# `tracer_core` is all of them.
foreach(part scene geometry packets footprint output render)
  add_subdirectory(${part})
endforeach()

add_library(tracer_core INTERFACE)
target_link_libraries(tracer_core INTERFACE tt_tracer_render tt_tracer_output tt_tracer_footprint tt_tracer_geometry
                      tt_tracer_packets tt_tracer_scene texture)
