#pragma once
// Added mass of an equivalent prolate spheroid (Lamb 1918/1932 k-factors, the
// closed forms in reference/lamb_spheroid_added_mass.csv): a cheap estimate of
// the Newton Jacobian's largest terms when no coefficient model exists
// (seed ch. 3.1.3.2: added-mass terms matter most, damping least).

#include "bodies/HydrodynamicDerivatives.hpp"

namespace oversea {

/// Lamb's inertia coefficients of a prolate spheroid.
struct LambCoefficients {
  Real k1 = 0;      ///< axial: X_u̇ = −k1 m_f
  Real k2 = 0;      ///< transverse: Y_v̇ = Z_ẇ = −k2 m_f
  Real kprime = 0;  ///< rotational (pitch, yaw): M_q̇ = N_ṙ = −k' I_f
};

/// Coefficients for length/diameter `length_over_diameter` ≥ 1 (1 = sphere:
/// k1 = k2 = ½, k' = 0). InputError below 1 (oblate bodies are not covered).
LambCoefficients lamb_spheroid_coefficients(Real length_over_diameter);

/// Added-mass matrix about the body origin of a prolate spheroid of `length`
/// and `diameter` [m] with its axis along body x and its centre at `centre`
/// from the body origin, in water of `density`; fluid mass m_f = ρ(4/3)πab²,
/// I_f = m_f(a² + b²)/5 (a, b semi-axes). Roll added mass is zero (axisymmetric
/// body) and damping is left zero. InputError for non-positive sizes.
HydrodynamicDerivatives equivalent_spheroid_derivatives(Real length, Real diameter, Real density,
                                                        const Vec3& centre = Vec3::Zero());

}  // namespace oversea
