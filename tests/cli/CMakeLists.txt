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
  # Files other cases include (`include:`) are parts, not cases.
  if(case_name MATCHES "\\.include\\.yaml$")
    continue()
  endif()
  # Cases with a time loop run two steps; the others are meshed.
  file(STRINGS ${case_file} time_section REGEX "^time:")
  if(time_section)
    add_test(NAME "case:${case_name}"
             COMMAND oversea run ${case_file} --out ${PROJECT_BINARY_DIR}/case-runs/${case_name}
                     --set time.steps=2)
  else()
    add_test(NAME "case:${case_name}"
             COMMAND oversea mesh ${case_file} --out ${PROJECT_BINARY_DIR}/case-runs/${case_name})
  endif()
  set_tests_properties("case:${case_name}" PROPERTIES LABELS "cases" TIMEOUT 600)
endforeach()

# Checkpoint and restart, bit for bit on 1 and 2 ranks.
add_test(NAME restart COMMAND ${OVERSEA_PYTHON} -m unittest -v test_restart
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(restart PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)

# Overset assembly and coupling through the command.
add_test(NAME overset COMMAND ${OVERSEA_PYTHON} -m unittest -v test_overset
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(overset PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)

# The Re = 100 sphere on overset grids at CI resolution: 3-D hole cutting and
# the drag (the full resolution is in test_flow_long).
add_test(NAME sphere-overset COMMAND ${OVERSEA_PYTHON} -m unittest -v test_sphere
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sphere-overset PROPERTIES LABELS "verification" ENVIRONMENT "${cli_env}" TIMEOUT 600)

# The flow solver against published data, at a resolution CI can afford, and
# 1 vs 2 ranks. The full-resolution cases carry the label `long`.
add_test(NAME flow-verification COMMAND ${OVERSEA_PYTHON} -m unittest -v test_flow
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(flow-verification PROPERTIES LABELS "verification" ENVIRONMENT "${cli_env}" TIMEOUT 900)
add_test(NAME flow-verification-long COMMAND ${OVERSEA_PYTHON} -m unittest -v test_flow_long
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(flow-verification-long PROPERTIES LABELS "long" ENVIRONMENT "${cli_env}" TIMEOUT 10800)

# Moving grids through the command (issue 5).
add_test(NAME moving-grids COMMAND ${OVERSEA_PYTHON} -m unittest -v test_moving
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(moving-grids PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)

# Free bodies coupled to the flow (issue 5).
add_test(NAME free-bodies COMMAND ${OVERSEA_PYTHON} -m unittest -v test_bodies
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(free-bodies PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)

# k-omega SST (issue 6): the TMR flat plate, coarse in CI, the case's grid `long`.
add_test(NAME turbulence COMMAND ${OVERSEA_PYTHON} -m unittest -v test_turbulence
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(turbulence PROPERTIES LABELS "verification" ENVIRONMENT "${cli_env}" TIMEOUT 900)
add_test(NAME turbulence-long COMMAND ${OVERSEA_PYTHON} -m unittest -v test_turbulence_long
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(turbulence-long PROPERTIES LABELS "long" ENVIRONMENT "${cli_env}" TIMEOUT 3600)

# Fast mode (issue 8): the rising runs S1, S8, S9 against the seed's findings,
# the turning circle and zig-zag, and bad input.
add_test(NAME manoeuvres COMMAND ${OVERSEA_PYTHON} -m unittest -v test_manoeuvre
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(manoeuvres PROPERTIES LABELS "verification" ENVIRONMENT "${cli_env}" TIMEOUT 600)
