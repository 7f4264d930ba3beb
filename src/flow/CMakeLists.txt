file(GLOB flow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(flow SOURCES ${flow_sources} DEPENDS oversea_fv)
