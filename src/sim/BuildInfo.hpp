#pragma once
// What this build of oversea is and what it was built with, for --version and
// for the header of every log and summary.

#include <string>
#include <utility>
#include <vector>

namespace oversea {

/// oversea's own version, e.g. "0.1.0".
std::string oversea_version();

/// (library, version) pairs: PETSc, VTK, CGAL, FCL, Eigen, MPI.
std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace oversea
