# The MPI-aware unit tests again on 2 ranks: every parallel feature must give
# the same answer on 1 and 2 ranks (the 1-rank runs are the plain unit tests).
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
function(oversea_mpi_test target filter)
  add_test(NAME "mpi2:${target}:${filter}"
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:${target}> --gtest_filter=${filter})
  set_tests_properties("mpi2:${target}:${filter}" PROPERTIES LABELS "unit;mpi" ENVIRONMENT "${mpi_env}" TIMEOUT 300)
endfunction()
oversea_mpi_test(unit_mesh "Partition.*")
oversea_mpi_test(unit_linalg "PetscSession.*:DofNumbering.*:LinearSystem.*:LinearSolver.*")
