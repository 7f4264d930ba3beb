file(GLOB turbulence_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(turbulence SOURCES ${turbulence_sources} DEPENDS oversea_fv oversea_assembly)
