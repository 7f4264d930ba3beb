file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
oversea_module(sim SOURCES ${sim_sources}
  DEPENDS oversea_core oversea_mesh oversea_grids oversea_assembly oversea_bodies oversea_linalg oversea_flow oversea_turbulence
  PRIVATE_DEPENDS ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS oversea_sim MODULES ${VTK_LIBRARIES})
target_compile_definitions(oversea_sim PRIVATE OVERSEA_VERSION="${PROJECT_VERSION}"
  OVERSEA_POST_DIR="${PROJECT_SOURCE_DIR}/post" OVERSEA_PYTHON="${OVERSEA_PYTHON}")
# The demo case is compiled in, so `oversea demo` works from any directory.
file(READ ${PROJECT_SOURCE_DIR}/cases/demo.yaml OVERSEA_DEMO_CASE)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/DemoCase.hpp.in ${PROJECT_BINARY_DIR}/generated/sim/DemoCase.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/demo.yaml)
target_include_directories(oversea_sim PRIVATE ${PROJECT_BINARY_DIR}/generated)
