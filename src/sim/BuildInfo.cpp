#include "sim/BuildInfo.hpp"

#include <mpi.h>
#include <vtkVersion.h>

#include <Eigen/Core>

#include "assembly/LibraryVersions.hpp"
#include "linalg/PetscSession.hpp"

namespace oversea {

std::string oversea_version() {
  return OVERSEA_VERSION;
}

std::vector<std::pair<std::string, std::string>> library_versions() {
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(mpi, &length);
  std::string mpi_version(mpi, static_cast<std::size_t>(length));
  // Keep the first line ("Open MPI v4.1.4, package: ...") up to the comma.
  mpi_version = mpi_version.substr(0, mpi_version.find_first_of(",\n"));
  return {
      {"PETSc", petsc_version() + (petsc_has_hypre() ? " (with hypre)" : " (without hypre)")},
      {"VTK", vtkVersion::GetVTKVersion()},
      {"CGAL", cgal_version()},
      {"FCL", fcl_version()},
      {"Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"MPI", mpi_version},
  };
}

}  // namespace oversea
