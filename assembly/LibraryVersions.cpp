#include "assembly/LibraryVersions.hpp"

#include <CGAL/config.h>
#include <CGAL/version.h>
#include <fcl/config.h>

namespace oversea {

std::string cgal_version() {
  return CGAL_STRINGIZE(CGAL_VERSION);
}

std::string fcl_version() {
  return FCL_VERSION;
}

}  // namespace oversea
