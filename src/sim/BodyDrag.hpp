#pragma once
// Force coefficients of a 3-D body in a uniform stream along +x (a sphere, by
// default): drag split into its pressure and viscous parts, and the two
// lateral coefficients, which vanish by symmetry for an axisymmetric body at
// zero incidence and so measure how symmetric the discrete solution is.

#include <optional>

#include "core/Types.hpp"

namespace oversea {

/// Reference quantities of the coefficients: C = F / (½ρU²A).
struct BodyReference {
  Real area = 0.0;     ///< A [m²]; for a sphere the frontal area πD²/4
  Real speed = 1.0;    ///< U, free-stream speed along +x [m/s]
  Real density = 1.0;  ///< ρ [kg/m³]
};

/// The reference of a sphere of diameter D [m]: A = πD²/4.
BodyReference sphere_reference(Real diameter, Real speed, Real density);

/// Force coefficients, inertial axes.
struct BodyForceCoefficients {
  Real cd = 0;           ///< drag, x: pressure + viscous
  Real cd_pressure = 0;  ///< x part of the pressure force
  Real cd_viscous = 0;   ///< x part of the viscous (wall shear) force
  Real cy = 0;           ///< lateral force along y, pressure + viscous
  Real cz = 0;           ///< lateral force along z, pressure + viscous
};

/// Coefficients of the pressure and viscous forces on the body [N] (as
/// PimpleSolver::patch_force gives them, density included).
BodyForceCoefficients body_force_coefficients(const Vec3& pressure_force, const Vec3& viscous_force,
                                              const BodyReference& ref);

/// Clift, Grace & Weber (1978) correlation of a sphere's steady drag,
/// Cd = 24/Re·(1 + 0.1935·Re^0.6305) (1.087 at Re = 100), or nothing outside
/// the range it is quoted for, 20 < Re ≤ 260.
std::optional<Real> sphere_drag_correlation(Real reynolds);

}  // namespace oversea
