cmake_minimum_required(VERSION 3.25)
project(oversea VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OVERSEA_WERROR "Treat warnings in oversea's own code as errors (CI)" OFF)
option(OVERSEA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OVERSEA_TESTS "Build the test suite" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

# Every module is one library; links point only down DESIGN.md's graph.
add_subdirectory(src/core)
add_subdirectory(src/mesh)
add_subdirectory(grids)
add_subdirectory(assembly)
add_subdirectory(bodies)
add_subdirectory(src/linalg)
add_subdirectory(src/fv)
add_subdirectory(src/flow)
add_subdirectory(src/sim)
add_subdirectory(src/app)

if(OVERSEA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
