# Benchmarks (bench/README.md). Only the assembly driver is compiled here; the
# Python scripts beside it run what is built.
add_executable(oversea_assembly_bench assembly/assembly_bench.cpp assembly/BenchConfiguration.cpp
                                      assembly/BenchOptions.cpp assembly/BenchResolution.cpp)
target_link_libraries(oversea_assembly_bench PRIVATE oversea_assembly oversea_grids oversea_warnings)
set_target_properties(oversea_assembly_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                        ${PROJECT_BINARY_DIR}/bench)

# The driver at 150 k cells (about 2 s), so it does not rot: its JSON is
# checked for holes cut by every body, orphans within the limit and a
# re-assembly that agrees with the full one (bench/assembly/smoke_test.py).
# Not a timing test.
if(OVERSEA_TESTS)
  # This directory is added before the top level enables testing.
  enable_testing()
  add_test(NAME bench-assembly-smoke
           COMMAND ${OVERSEA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/assembly/smoke_test.py
                   $<TARGET_FILE:oversea_assembly_bench>)
  set_tests_properties(bench-assembly-smoke PROPERTIES LABELS "bench" TIMEOUT 120)
endif()
