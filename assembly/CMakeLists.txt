file(GLOB assembly_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# CGAL stays PRIVATE here: it adds -frounding-math to whatever links it.
oversea_module(assembly SOURCES ${assembly_sources} DEPENDS oversea_mesh PRIVATE_DEPENDS CGAL::CGAL fcl)
# GCC 12 under the sanitizers reports maybe-uninitialized inside CGAL's
# Epic_converter (a default-constructed Ray_3 returned with false), which the
# corefinement instantiates; it is CGAL's code and harmless, and -Werror
# would stop the CI's sanitizer build on it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/SolidUnion.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-maybe-uninitialized)
