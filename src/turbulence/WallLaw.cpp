#include "turbulence/WallLaw.hpp"

#include <cmath>

namespace oversea {

Real spalding_y_plus(Real u_plus, const WallLawConstants& c) {
  const Real ku = c.kappa * u_plus;
  return u_plus +
         std::exp(-c.kappa * c.b) * (std::exp(ku) - 1 - ku - ku * ku / 2 - ku * ku * ku / 6);
}

Real spalding_friction_velocity(Real speed, Real y, Real nu, const WallLawConstants& c) {
  if (!(speed > 0))
    return 0.0;
  // Solve g(u+) = u+ · y+(u+) − Re_y = 0, Re_y = speed·y/ν (y+ = Re_y/u+),
  // for u+ by Newton from the sublayer's √Re_y, bracketed so it cannot
  // leave (0, upper]; g is increasing in u+.
  const Real re_y = speed * y / nu;
  auto g = [&](Real up) { return up * spalding_y_plus(up, c) - re_y; };
  Real lo = 0, hi = std::sqrt(re_y) + 1;
  while (g(hi) < 0)
    hi *= 2;
  Real up = std::min(std::sqrt(re_y), hi);
  for (int it = 0; it < 100; ++it) {
    const Real value = g(up);
    if (value > 0)
      hi = up;
    else
      lo = up;
    const Real ku = c.kappa * up;
    const Real dy_du =
        1 + std::exp(-c.kappa * c.b) * c.kappa * (std::exp(ku) - 1 - ku - ku * ku / 2);
    const Real slope = spalding_y_plus(up, c) + up * dy_du;
    Real next = up - value / slope;
    if (!(next > lo && next < hi))
      next = 0.5 * (lo + hi);
    if (std::abs(next - up) <= 1e-14 * up) {
      up = next;
      break;
    }
    up = next;
  }
  return speed / up;
}

}  // namespace oversea
