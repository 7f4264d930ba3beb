# Tests of the `oversea` command as a user runs it: exit statuses, messages,
# output files (read back with VTK's Python bindings), --set, 1 vs 2 ranks, and
# every case under cases/ meshed so none rots.
set(cli_env "OVERSEA=$<TARGET_FILE:oversea>" "OVERSEA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "OVERSEA_MPIEXEC=${MPIEXEC_EXECUTABLE}")
add_test(NAME cli COMMAND ${OVERSEA_PYTHON} -m unittest -v test_cli
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)

file(GLOB_RECURSE case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(case_file ${case_files})
  file(RELATIVE_PATH case_name ${PROJECT_SOURCE_DIR}/cases ${case_file})
  add_test(NAME "case:${case_name}"
           COMMAND oversea mesh ${case_file} --out ${PROJECT_BINARY_DIR}/case-runs/${case_name})
  set_tests_properties("case:${case_name}" PROPERTIES LABELS "cases" TIMEOUT 600)
endforeach()
