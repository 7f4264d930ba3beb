file(GLOB fv_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(fv SOURCES ${fv_sources} DEPENDS oversea_linalg)
