file(GLOB assembly_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# CGAL stays PRIVATE here: it adds -frounding-math to whatever links it.
oversea_module(assembly SOURCES ${assembly_sources} DEPENDS oversea_mesh PRIVATE_DEPENDS CGAL::CGAL fcl)
