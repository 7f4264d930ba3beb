#pragma once
// Roll stability of a buoyantly rising submarine (seed ch. 5.4, Watt's
// quasi-steady one-DOF analysis of the rolling-moment equation).

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Margin of 5.2, B·BG·cos θ − ½ρL³U²·∂K'/∂Φ [N m/rad]: stable while > 0.
/// `buoyancy` B [N]; `bg` the height of the CB above the CG [m]; `pitch` θ
/// [rad]; ρ [kg/m³], L [m], U [m/s]; `dK_dPhi` the hydrodynamic stability
/// derivative ∂K'/∂Φ at Φ = 0 (nondimensional, per rad; > 0 destabilises).
Real roll_stability_margin(Real buoyancy, Real bg, Real pitch, Real density, Real length,
                           Real speed, Real dK_dPhi);

/// Velocity stability index U_S = √(B·BG·cos θ / (½ρL³ ∂K'/∂Φ)) − U (5.3)
/// [m/s]: the additional speed at which the submarine would become unstable
/// in roll, all else equal (> 0 stable). +∞ when ∂K'/∂Φ ≤ 0 (the flow does
/// not destabilise); −U when B·BG·cos θ ≤ 0 < ∂K'/∂Φ (unstable at any speed).
Real roll_stability_index(Real buoyancy, Real bg, Real pitch, Real density, Real length, Real speed,
                          Real dK_dPhi);

/// Equilibrium roll φ_E ≈ −(K_P + y_G W) / (∂K/∂Φ + z_B B) (5.5) [rad]:
/// propeller torque `propeller_torque` K_P [N m], lateral CG offset y_G [m],
/// weight W [N], the DIMENSIONAL hydrodynamic derivative ∂K/∂Φ =
/// ½ρL³U²∂K'/∂Φ [N m/rad], CB height z_B [m, negative above the CG, body axes
/// with origin at the CG] and buoyancy B [N]. Small-angle, p = r = 0, no
/// accelerations. NaN when the denominator is ≥ 0 (no stable equilibrium).
Real equilibrium_roll(Real propeller_torque, Real y_g, Real weight, Real dK_dPhi_dimensional,
                      Real z_b, Real buoyancy);

}  // namespace oversea
