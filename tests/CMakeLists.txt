# Unit tests: one GoogleTest executable per module (tests/unit/<module>/*.cpp),
# all with the MPI-aware main in tests/support.
add_library(oversea_test_main STATIC support/test_main.cpp)
target_link_libraries(oversea_test_main PUBLIC GTest::gtest oversea_core PRIVATE oversea_warnings)

include(GoogleTest)
function(oversea_unit_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(unit_${module} ${sources})
  target_link_libraries(unit_${module} PRIVATE oversea_test_main oversea_${module} oversea_warnings ${ARGN})
  target_include_directories(unit_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(unit_${module} PRIVATE
    OVERSEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OVERSEA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(unit_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

oversea_unit_tests(core)
oversea_unit_tests(mesh)
oversea_unit_tests(grids)
oversea_unit_tests(assembly)
oversea_unit_tests(bodies)
oversea_unit_tests(linalg)
oversea_unit_tests(fv)
oversea_unit_tests(flow)
oversea_unit_tests(turbulence)
oversea_unit_tests(sim ${VTK_LIBRARIES})

# The command-line tests need the binary.
if(TARGET oversea)
  add_subdirectory(cli)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)
endif()
