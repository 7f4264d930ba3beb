file(GLOB mesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(mesh SOURCES ${mesh_sources} DEPENDS oversea_core)
