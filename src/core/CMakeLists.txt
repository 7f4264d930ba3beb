file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(core SOURCES ${core_sources}
  DEPENDS Eigen3::Eigen MPI::MPI_CXX
  PRIVATE_DEPENDS yaml-cpp)
target_compile_definitions(oversea_core PUBLIC OMPI_SKIP_MPICXX=1)
