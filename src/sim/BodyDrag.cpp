#include "sim/BodyDrag.hpp"

#include <cmath>
#include <numbers>

namespace oversea {

BodyReference sphere_reference(Real diameter, Real speed, Real density) {
  return {0.25 * std::numbers::pi * diameter * diameter, speed, density};
}

BodyForceCoefficients body_force_coefficients(const Vec3& pressure_force, const Vec3& viscous_force,
                                              const BodyReference& ref) {
  const Real q = 0.5 * ref.density * ref.speed * ref.speed * ref.area;
  const Vec3 f = pressure_force + viscous_force;
  BodyForceCoefficients c;
  c.cd = f.x() / q;
  c.cd_pressure = pressure_force.x() / q;
  c.cd_viscous = viscous_force.x() / q;
  c.cy = f.y() / q;
  c.cz = f.z() / q;
  return c;
}

std::optional<Real> sphere_drag_correlation(Real reynolds) {
  if (!(reynolds > 20 && reynolds <= 260))
    return std::nullopt;
  return 24.0 / reynolds * (1.0 + 0.1935 * std::pow(reynolds, 0.6305));
}

}  // namespace oversea
