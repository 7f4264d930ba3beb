#pragma once
// The first-cell height that puts a body grid's first cell centre at a
// target y+ for a given speed: the friction velocity from the turbulent
// flat-plate skin friction at a distance x from the leading edge,
// Schlichting's C_f = (2 log10 Re_x − 0.65)^−2.3 (Schlichting, Boundary-Layer
// Theory, eq. 21.16; it falls slowly, so y+ is higher upstream of x and
// lower downstream), u_τ = U √(C_f / 2), and the centre at y = y+ ν / u_τ,
// half the cell's height.

#include <string>

#include "core/Types.hpp"

namespace oversea {

/// What the wall's first cell should resolve. Case keys of `wall_y_plus:`.
struct WallYPlusTarget {
  Real y_plus = 50;                 ///< at the first cell's centre [-]
  Real speed = 1;                   ///< free-stream speed [m/s]
  Real kinematic_viscosity = 1e-6;  ///< [m²/s]
  Real length = 1;                  ///< distance from the leading edge where y+ is met [m]
};

/// The spacing chosen and the estimate behind it.
struct WallSpacing {
  Real first_cell_height = 0;  ///< [m]
  Real reynolds = 0;           ///< U x / ν [-]
  Real skin_friction = 0;      ///< C_f at x [-]
  Real friction_velocity = 0;  ///< u_τ [m/s]
  /// One line for a grid's notes, e.g. "first cell 0.0118 m for y+ 50 at
  /// 3 m/s, x = 35 m (Re 1.2e8, Cf 0.00198, u_tau 0.0943 m/s)".
  std::string describe(const WallYPlusTarget& target) const;
};

/// Throws InputError starting with `context` unless every value is positive
/// and Re_x lies in [1e5, 1e10], where the formula holds.
WallSpacing wall_spacing_for_y_plus(const WallYPlusTarget& target, const std::string& context);

}  // namespace oversea
