#pragma once
// Mass, inertia and buoyancy of one rigid body, in body axes (x forward,
// y starboard, z down) relative to the body origin — the point whose motion
// the state describes and about which loads are given.

#include <functional>
#include <string>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Mass properties of a rigid body. The inertia tensor is about the BODY
/// ORIGIN (not the CG), as in the seed's mass matrix (ch. 2.1): diagonal
/// Ix, Iy, Iz and off-diagonals −Ixy, −Iyz, −Izx (tensor sign convention).
/// Weight includes floodwater carried with the body.
struct MassProperties {
  Real mass = 0;                           ///< m [kg]
  Vec3 centre_of_gravity = Vec3::Zero();   ///< (xG, yG, zG) [m] from the body origin
  Mat3 inertia = Mat3::Zero();             ///< tensor about the body origin [kg m²]
  Real volume = 0;                         ///< displaced volume V [m³] (0: not in water)
  Vec3 centre_of_buoyancy = Vec3::Zero();  ///< (xB, yB, zB) [m] from the body origin
  Real density = 1025;                     ///< ρ of the surrounding water [kg/m³]
  Real gravity = 9.80665;                  ///< g [m/s²]

  /// Weight W = m g [N].
  Real weight() const { return mass * gravity; }
  /// Buoyancy B = ρ V g [N].
  Real buoyancy() const { return density * volume * gravity; }
  /// Inertia tensor about the CG (parallel-axis theorem) [kg m²].
  Mat3 inertia_about_cg() const;
  /// Throws InputError naming `body` and the offending property unless the
  /// mass is positive, the inertia is symmetric, the inertia about the CG is
  /// positive definite with principal moments obeying the triangle inequality,
  /// and V, ρ, g are non-negative and finite.
  void validate(const std::string& body) const;
};

/// Mass properties as a function of time [s] (ballast blowing); rates of
/// change of mass and inertia are neglected in the equations (seed ch. 2.1).
using MassSchedule = std::function<MassProperties(Real time)>;

/// Schedule that always returns `properties`.
MassSchedule constant_mass(const MassProperties& properties);

/// The 6×6 rigid-body mass matrix of the seed (2.1) for s = [u v w p q r]:
/// [[m I, −m S(rG)], [m S(rG), I_O]] with S(a)b = a × b.
Mat6 rigid_body_mass_matrix(const MassProperties& properties);

}  // namespace oversea
