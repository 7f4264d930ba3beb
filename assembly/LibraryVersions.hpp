#pragma once
// Versions of the computational-geometry libraries assembly is built with
// (CGAL stays private to this module, so the version is asked for here).

#include <string>

namespace oversea {

/// CGAL version this build uses, e.g. "5.5.1".
std::string cgal_version();
/// FCL version this build uses, e.g. "0.7.0".
std::string fcl_version();

}  // namespace oversea
