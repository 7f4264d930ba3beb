#pragma once
// The check every prescribed motion must pass, shared by their tests.

#include <gtest/gtest.h>

#include "bodies/PrescribedMotion.hpp"

namespace oversea::test {

/// The inertial velocity and body rates of a motion agree with central
/// differences of its pose, and the acceleration with those of its velocity.
inline void expect_consistent(const PrescribedMotion& m, Real t, Real tol) {
  const Real h = 1e-5;
  const BodyState s = m.state_at(t), p = m.state_at(t + h), n = m.state_at(t - h);
  EXPECT_LT((s.inertial_velocity() - (p.position - n.position) / (2 * h)).norm(), tol) << t;
  const Eigen::Quaterniond dq = n.attitude.conjugate() * p.attitude;
  const Eigen::AngleAxisd aa(dq);
  EXPECT_LT((Vec3(s.velocity.tail<3>()) - aa.axis() * aa.angle() / (2 * h)).norm(), tol) << t;
  EXPECT_LT((s.acceleration - (p.velocity - n.velocity) / (2 * h)).norm(), tol) << t;
}

}  // namespace oversea::test
