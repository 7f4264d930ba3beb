#include "grids/WallSpacing.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {

std::string WallSpacing::describe(const WallYPlusTarget& t) const {
  std::ostringstream d;
  d.precision(4);
  d << "first cell " << first_cell_height << " m for y+ " << t.y_plus << " at its centre at "
    << t.speed << " m/s, x = " << t.length << " m (Re " << reynolds << ", Cf " << skin_friction
    << " from Schlichting's flat plate, u_tau " << friction_velocity << " m/s)";
  return d.str();
}

WallSpacing wall_spacing_for_y_plus(const WallYPlusTarget& t, const std::string& context) {
  auto positive = [](Real v) { return std::isfinite(v) && v > 0; };
  if (!positive(t.y_plus) || !positive(t.speed) || !positive(t.kinematic_viscosity) ||
      !positive(t.length)) {
    throw InputError(context + "y_plus, speed, kinematic_viscosity and length must be positive");
  }
  WallSpacing w;
  w.reynolds = t.speed * t.length / t.kinematic_viscosity;
  if (!(w.reynolds >= 1e5 && w.reynolds <= 1e10)) {
    std::ostringstream m;
    m << context << "Re_x = speed x length / kinematic_viscosity = " << w.reynolds
      << " is outside [1e5, 1e10], where the turbulent flat-plate friction holds; give "
      << "first_cell_height instead";
    throw InputError(m.str());
  }
  w.skin_friction = std::pow(2 * std::log10(w.reynolds) - 0.65, -2.3);
  w.friction_velocity = t.speed * std::sqrt(0.5 * w.skin_friction);
  w.first_cell_height = 2 * t.y_plus * t.kinematic_viscosity / w.friction_velocity;
  return w;
}

}  // namespace oversea
