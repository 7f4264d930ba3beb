#pragma once
// Spalding's (1961) single formula for the law of the wall, valid from the
// viscous sublayer through the buffer layer into the log layer:
//
//   y+ = u+ + e^(−κB) [e^(κu+) − 1 − κu+ − (κu+)²/2 − (κu+)³/6]
//
// (κ = 0.41, B = 5.2), so one friction velocity serves a wall cell at any
// y+ from 1 to 300: the automatic wall treatment of the SST model.

#include "core/Types.hpp"

namespace oversea {

/// Constants of the law of the wall.
struct WallLawConstants {
  Real kappa = 0.41;
  Real b = 5.2;
};

/// y+ of u+ by Spalding's formula.
Real spalding_y_plus(Real u_plus, const WallLawConstants& c = {});

/// The friction velocity u_τ [m/s] for which Spalding's law puts a point at
/// distance `y` [m] from the wall moving at `speed` [m/s] relative to it
/// (ν [m²/s]). Zero for zero speed; u_τ² → ν·speed/y in the sublayer.
Real spalding_friction_velocity(Real speed, Real y, Real nu, const WallLawConstants& c = {});

}  // namespace oversea
