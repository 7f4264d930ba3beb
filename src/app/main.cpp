// The `oversea` command: parses the command line, runs the sub-command, and
// turns every oversea::Error into its message and exit status (DESIGN.md).
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <thread>

#include "app/CommandLine.hpp"
#include "core/Communicator.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "linalg/PetscSession.hpp"
#include "sim/BuildInfo.hpp"

namespace {

int dispatch(const oversea::CommandLine& cl, const oversea::Communicator& comm, oversea::Log& log) {
  using namespace oversea;
  if (cl.command == "help") {
    if (comm.rank() == 0)
      std::cout << usage_text();
    return 0;
  }
  if (cl.command == "version") {
    if (comm.rank() == 0) {
      std::cout << "oversea " << oversea_version() << '\n';
      for (const auto& [name, version] : library_versions())
        std::cout << "  " << name << ' ' << version << '\n';
    }
    return 0;
  }
  if (cl.command == "run")
    return run_command(cl.arguments, comm, log);
  if (cl.command == "mesh")
    return mesh_command(cl.arguments, comm, log);
  if (cl.command == "check")
    return check_command(cl.arguments, comm, log);
  return demo_command(cl.arguments, comm, log);
}

}  // namespace

int main(int argc, char** argv) {
  oversea::MpiSession mpi(&argc, &argv);
  // PETSc options come from case files only (PetscSession ignores argv).
  oversea::PetscSession petsc;
  const oversea::Communicator comm;
  oversea::Log log(std::cout, comm.rank() == 0);
  int status = 0;
  std::string message;
  try {
    const auto cl = oversea::parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
    status = dispatch(cl, comm, log);
  } catch (const oversea::Error& e) {
    message = std::string("oversea: error: ") + e.what();
    status = static_cast<int>(e.status());
  } catch (const std::exception& e) {
    message = std::string("oversea: internal error: ") + e.what();
    status = static_cast<int>(oversea::ExitStatus::internal);
  }
  if (status != 0) {
    if (comm.size() > 1 && comm.rank() != 0) {
      // Every rank reads the same input, so rank 0 usually fails alike and
      // speaks for all; give it time to print and abort the job. A failure of
      // this rank alone is printed after the pause.
      std::this_thread::sleep_for(std::chrono::seconds(2));
      std::cerr << "[rank " << comm.rank() << "] ";
    }
    std::cerr << message << '\n' << std::flush;
    if (comm.size() > 1)
      MPI_Abort(comm.raw(), status);
  }
  return status;
}
