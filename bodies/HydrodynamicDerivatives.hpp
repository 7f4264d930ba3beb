#pragma once
// Linear estimate of how hydrodynamic loads respond to the motion, for the
// Newton corrector's approximate Jacobian only: it never enters the loads.

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// F_H ≈ F_H0 − M_A ṡ + D s, body axes about the body origin.
struct HydrodynamicDerivatives {
  /// Added-mass matrix M_A = −∂F_H/∂ṡ (positive for a body in water, e.g.
  /// M_A(1,1) = −Y_v̇) [kg, kg m, kg m²].
  Mat6 added_mass = Mat6::Zero();
  /// Damping derivatives D = ∂F_H/∂s (e.g. D(2,2) = Z_w, negative when the
  /// flow resists heave) [N s/m, N s, N m s].
  Mat6 damping = Mat6::Zero();

  /// Both matrices multiplied by `factor` (to study a mis-estimated Jacobian).
  HydrodynamicDerivatives scaled(Real factor) const {
    return {factor * added_mass, factor * damping};
  }
};

}  // namespace oversea
