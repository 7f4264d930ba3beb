file(GLOB grids_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(grids SOURCES ${grids_sources} DEPENDS oversea_mesh)
