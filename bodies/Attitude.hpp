#pragma once
// Attitude of a body: unit quaternion q mapping body axes (x forward,
// y starboard, z down) to inertial axes (x0 North, y0 East, z0 down), and the
// seed's Euler angles (ch. 2.1): from inertial axes yaw ψ about z, then pitch θ
// about the new y, then roll φ about the new x, so R = Rz(ψ) Ry(θ) Rx(φ), the
// same convention as mesh/RigidTransform::from_euler. The quaternion is what is
// stored and integrated (no singular orientation); Euler angles are for input
// and output only.

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Euler angles [rad] in the seed's yaw–pitch–roll order.
struct EulerAngles {
  Real yaw = 0;    ///< ψ, about the inertial z0 axis (heading), in (−π, π]
  Real pitch = 0;  ///< θ, about the intermediate y axis (bow up positive), in [−π/2, π/2]
  Real roll = 0;   ///< φ, about the body x axis (starboard down positive), in (−π, π]
};

/// Body-to-inertial rotation of yaw ψ, pitch θ, roll φ (R = Rz(ψ) Ry(θ) Rx(φ)).
Eigen::Quaterniond quaternion_from_euler(const EulerAngles& angles);

/// Euler angles of a rotation. Pitch is taken with atan2 from the whole matrix,
/// so it stays accurate near θ = ±90°; there (gimbal lock) only ψ − φ (θ = +90°)
/// or ψ + φ (θ = −90°) is defined, and the roll is reported as zero.
EulerAngles euler_from_quaternion(const Eigen::Quaterniond& attitude);

/// Rotation angle [rad, in [0, π]] that takes attitude `a` to attitude `b`:
/// the size of an attitude change, independent of the quaternion's sign.
Real rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// Euler-angle rates [ψ̇ θ̇ φ̇ as yaw, pitch, roll] from body rates ω = [p q r]
/// (seed 2.2d–f). Singular at θ = ±90°: for output only, never integrated.
EulerAngles euler_rates(const EulerAngles& angles, const Vec3& body_rates);

/// Body rates ω = [p q r] from Euler angles and their rates (inverse of 2.2d–f);
/// defined everywhere, used by tabulated trajectories.
Vec3 body_rates_from_euler_rates(const EulerAngles& angles, const EulerAngles& rates);

}  // namespace oversea
