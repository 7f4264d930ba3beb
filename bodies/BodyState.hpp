#pragma once
// Kinematic state of one rigid body at one time.

#include "bodies/Attitude.hpp"
#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Position, attitude, body-axis velocity and acceleration of a body. The
/// acceleration is part of the state because hydrodynamic loads depend on it
/// (added mass) and the predictor extrapolates from it.
struct BodyState {
  Vec3 position = Vec3::Zero();  ///< body origin [x0 y0 z0] in inertial axes [m]
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body to inertial
  Vec6 velocity = Vec6::Zero();      ///< s = [u v w p q r], body axes [m/s, rad/s]
  Vec6 acceleration = Vec6::Zero();  ///< ṡ, body axes [m/s², rad/s²]

  /// Euler angles ψ, θ, φ of the attitude (seed convention).
  EulerAngles euler() const { return euler_from_quaternion(attitude); }
  /// Inertial velocity of the body origin [m/s].
  Vec3 inertial_velocity() const { return attitude.normalized() * Vec3(velocity.head<3>()); }
};

/// The integrated 13-vector y = [s, position, quaternion (w x y z)] of a state.
Vec13 pack_state(const BodyState& state);
/// State from y (quaternion normalised) and the acceleration ṡ.
BodyState unpack_state(const Vec13& y, const Vec6& acceleration);
/// The quaternion of y as an Eigen quaternion, normalised.
Eigen::Quaterniond attitude_of(const Vec13& y);

}  // namespace oversea
