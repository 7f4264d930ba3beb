#include "bodies/RollStability.hpp"

#include <cmath>
#include <limits>

namespace oversea {

Real roll_stability_margin(Real buoyancy, Real bg, Real pitch, Real density, Real length,
                           Real speed, Real dK_dPhi) {
  return buoyancy * bg * std::cos(pitch) -
         0.5 * density * length * length * length * speed * speed * dK_dPhi;
}

Real roll_stability_index(Real buoyancy, Real bg, Real pitch, Real density, Real length, Real speed,
                          Real dK_dPhi) {
  if (!(dK_dPhi > 0))
    return std::numeric_limits<Real>::infinity();
  const Real restoring = buoyancy * bg * std::cos(pitch);
  if (restoring <= 0)
    return -speed;
  return std::sqrt(restoring / (0.5 * density * length * length * length * dK_dPhi)) - speed;
}

Real equilibrium_roll(Real propeller_torque, Real y_g, Real weight, Real dK_dPhi_dimensional,
                      Real z_b, Real buoyancy) {
  const Real stiffness = dK_dPhi_dimensional + z_b * buoyancy;
  if (!(stiffness < 0))
    return std::numeric_limits<Real>::quiet_NaN();
  return -(propeller_torque + y_g * weight) / stiffness;
}

}  // namespace oversea
