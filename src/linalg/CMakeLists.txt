file(GLOB linalg_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# PETSc's pkg-config flags lack MPI's include directory: MPI comes through core.
oversea_module(linalg SOURCES ${linalg_sources} DEPENDS oversea_mesh oversea_assembly PkgConfig::PETSC)
