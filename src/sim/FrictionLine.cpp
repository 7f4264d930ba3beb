#include "sim/FrictionLine.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {

Real ittc1957_friction(Real reynolds) {
  if (!(std::isfinite(reynolds) && reynolds >= 1e3)) {
    std::ostringstream m;
    m << "the ITTC-1957 friction line needs a Reynolds number of at least 1e3 (it fits "
      << "turbulent hulls, 1e5 to 1e10); got " << reynolds;
    throw InputError(m.str());
  }
  const Real lg = std::log10(reynolds) - 2;
  return 0.075 / (lg * lg);
}

}  // namespace oversea
