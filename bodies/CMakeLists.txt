file(GLOB bodies_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Rigid-body dynamics knows nothing of the flow: Eigen (through core) only.
oversea_module(bodies SOURCES ${bodies_sources} DEPENDS oversea_core)
