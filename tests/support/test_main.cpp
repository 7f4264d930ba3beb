// GoogleTest main shared by every unit-test executable: starts MPI once (fast
// singleton start-up, see TOOLCHAIN.md) so tests of MPI-aware code run under
// plain ctest and under mpirun alike.
#include <gtest/gtest.h>
#include <mpi.h>

#include "core/Communicator.hpp"

int main(int argc, char** argv) {
  // MpiSession gives singletons fast start-up and a private session directory
  // (ctest runs many test processes at once).
  oversea::MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    // Only rank 0 prints results; failures on other ranks still fail the run.
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int result = RUN_ALL_TESTS();
  int worst = 0;
  MPI_Allreduce(&result, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}
