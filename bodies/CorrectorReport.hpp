#pragma once
// What one corrector iteration changed, so a driver can stop iterating.

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Size of the last correction of one body's state at the new time level.
struct CorrectorReport {
  int iteration = 0;                ///< correctors done in this step (1 after the first)
  Real position_increment = 0;      ///< |Δ body-origin position| [m]
  Real angle_increment = 0;         ///< rotation between the last two attitudes [rad]
  Real velocity_increment = 0;      ///< max |Δu|, |Δv|, |Δw| [m/s]
  Real angular_rate_increment = 0;  ///< max |Δp|, |Δq|, |Δr| [rad/s]
  Real acceleration_increment = 0;  ///< max |Δ(u̇ v̇ ẇ)| [m/s²], for diagnostics
  bool converged = false;           ///< all increments within the tolerances
};

}  // namespace oversea
