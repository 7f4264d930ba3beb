#pragma once
// Right-hand side of the rigid-body equations of motion in body axes,
// M ṡ = f − b (seed 2.1), and the kinematics (2.2, with a quaternion in place
// of the Euler angles). Free functions on small values: no state, no flow.
// Loads are [X Y Z K M N] in body axes about the body origin.

#include "bodies/BodyTypes.hpp"
#include "bodies/DofMask.hpp"
#include "bodies/MassProperties.hpp"

namespace oversea {

/// Inertial coupling vector b(s) of the body-axis equations with CG offset
/// (Gertler–Hagen / Fossen C_RB(ν)ν; seed 2.1):
/// b = [m(ω×v + ω×(ω×rG)); ω×(I_O ω) + m rG×(ω×v)] with v = [u v w], ω = [p q r].
Vec6 inertial_coupling(const MassProperties& properties, const Vec6& velocity);

/// Weight W at the CG and buoyancy B = ρVg at the CB, resolved in body axes for
/// `attitude` (body-to-inertial). Gravity acts along +z0 (down).
Vec6 hydrostatic_load(const MassProperties& properties, const Eigen::Quaterniond& attitude);

/// Inertial position rate [ẋ0 ẏ0 ż0] = R v (seed 2.2a–c).
Vec3 position_rate(const Eigen::Quaterniond& attitude, const Vec6& velocity);

/// Rate of the quaternion components [ẇ ẋ ẏ ż] = ½ q ⊗ (0, ω), ω in body axes.
/// Replaces the Euler-angle rates 2.2d–f, which are singular at θ = ±90°.
Vec4 quaternion_rate(const Eigen::Quaterniond& attitude, const Vec3& body_rates);

/// Body acceleration ṡ solving M ṡ = f − b on the free DOFs, with f =
/// hydrostatics + `external_load`, and ṡ = 0 on the fixed ones. `external_load`
/// must not depend on ṡ here (explicit form, e.g. with added mass moved into
/// the mass matrix by the caller).
Vec6 rigid_body_acceleration(const Mat6& mass_matrix, const MassProperties& properties,
                             const Vec6& velocity, const Eigen::Quaterniond& attitude,
                             const Vec6& external_load, const DofMask& mask);

/// Imbalance f − b − M ṡ of the equations of motion [N, N m] for a given
/// acceleration and hydrodynamic load.
Vec6 equation_imbalance(const MassProperties& properties, const Vec6& velocity,
                        const Vec6& acceleration, const Eigen::Quaterniond& attitude,
                        const Vec6& hydrodynamic_load);

}  // namespace oversea
