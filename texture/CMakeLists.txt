# The texture library: storage, colour, wrap, pyramids, tables and every filter. No Embree here.
file(GLOB texture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(texture STATIC ${texture_sources})
target_include_directories(texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(texture PUBLIC glm::glm TBB::tbb PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
