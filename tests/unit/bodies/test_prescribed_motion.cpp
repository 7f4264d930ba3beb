// Prescribed motions (constant velocity, speed ramp, tabulated trajectory) and
// the prescribed/free schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "MotionConsistency.hpp"
#include "bodies/ConstantVelocityMotion.hpp"
#include "bodies/MotionSchedule.hpp"
#include "bodies/SpeedRampMotion.hpp"
#include "bodies/TabulatedMotion.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

using test::expect_consistent;

TEST(PrescribedMotion, ConstantVelocityStraightAndTurning) {
  BodyState start;
  start.position = Vec3(10, -5, 100);
  start.attitude = quaternion_from_euler({std::numbers::pi / 4, 0, 0});
  start.velocity << 3, 0, 0, 0, 0, 0;
  const ConstantVelocityMotion straight(2.0, start);
  const BodyState s = straight.state_at(12.0);
  EXPECT_LT((s.position - Vec3(10 + 30 / std::sqrt(2.0), -5 + 30 / std::sqrt(2.0), 100)).norm(),
            1e-12);
  EXPECT_EQ(s.velocity, start.velocity);
  EXPECT_EQ(s.acceleration, Vec6::Zero());

  // Steady turn at yaw rate r: a circle of radius u / r, back after 2π / r.
  start.velocity << 3, 0, 0, 0, 0, 0.1;
  const ConstantVelocityMotion turn(0.0, start);
  const Real period = 2 * std::numbers::pi / 0.1;
  EXPECT_LT((turn.state_at(period).position - start.position).norm(), 1e-10);
  const Vec3 half = turn.state_at(period / 2).position - start.position;
  EXPECT_NEAR(half.norm(), 2 * 3 / 0.1, 1e-10);
  EXPECT_NEAR(turn.state_at(period / 2).euler().yaw, std::numbers::pi / 4 - std::numbers::pi,
              1e-12);
  expect_consistent(turn, 7.3, 1e-8);
  expect_consistent(turn, 1e-7, 1e-8);  // small-angle series branch
}

TEST(PrescribedMotion, SpeedRampOverTimeAndOverDistance) {
  SpeedRampOptions o;
  o.start_position = Vec3(-475, 0, 0);
  o.start_time = 10;
  o.initial_speed = 3;
  o.final_speed = 7;
  o.distance = 25;  // the tanker accelerates over 25 m (seed ch. 3.5)
  const SpeedRampMotion ramp(o);
  EXPECT_NEAR(ramp.duration(), 5.0, 1e-14);
  EXPECT_NEAR(ramp.state_at(15).position.x(), -450, 1e-12);
  EXPECT_NEAR(ramp.state_at(5).position.x(), -490, 1e-12);
  EXPECT_NEAR(ramp.state_at(12.5).velocity(0), 5, 1e-14);
  EXPECT_NEAR(ramp.state_at(12.5).acceleration(0), 0.8, 1e-14);
  EXPECT_NEAR(ramp.state_at(20).position.x(), -450 + 35, 1e-12);
  EXPECT_EQ(ramp.state_at(20).velocity(0), 7);
  EXPECT_EQ(ramp.state_at(20).acceleration(0), 0);
  expect_consistent(ramp, 12.5, 1e-8);

  SpeedRampOptions t;
  t.initial_speed = 0;
  t.final_speed = 3;
  t.duration = 24;  // from rest to 3 m/s in 24 s (run C5)
  t.attitude = quaternion_from_euler({std::numbers::pi / 2, 0, 0});  // heading East
  const SpeedRampMotion from_rest(t);
  EXPECT_NEAR(from_rest.state_at(24).position.y(), 36, 1e-12);
  EXPECT_NEAR(from_rest.state_at(24).position.x(), 0, 1e-12);
  EXPECT_NEAR(from_rest.state_at(60).position.y(), 36 + 3 * 36, 1e-12);

  SpeedRampOptions bad = t;
  bad.distance = 10;  // both given
  EXPECT_THROW(SpeedRampMotion{bad}, InputError);
  bad = t;
  bad.duration = -1;
  EXPECT_THROW(SpeedRampMotion{bad}, InputError);
}

TEST(PrescribedMotion, TabulatedIsExactForQuadraticMotionAndConsistent) {
  // x0 = 2t + 0.1t², z0 = 50 − 0.05t², ψ = 0.02t², θ = 0.1 − 0.01t, φ = 0.03t;
  // uneven spacing.
  std::vector<TrajectorySample> table;
  for (Real t : {0.0, 0.7, 1.5, 2.0, 3.1, 4.0, 5.5}) {
    TrajectorySample s;
    s.time = t;
    s.position = Vec3(2 * t + 0.1 * t * t, 0, 50 - 0.05 * t * t);
    s.angles = {0.02 * t * t, 0.1 - 0.01 * t, 0.03 * t};
    table.push_back(s);
  }
  const TabulatedMotion m(table);
  EXPECT_EQ(m.start_time(), 0.0);
  EXPECT_EQ(m.end_time(), 5.5);
  for (Real t : {0.0, 0.3, 1.7, 2.0, 4.9, 5.5}) {
    const BodyState s = m.state_at(t);
    EXPECT_NEAR(s.position.x(), 2 * t + 0.1 * t * t, 1e-12);
    EXPECT_NEAR(s.position.z(), 50 - 0.05 * t * t, 1e-12);
    EXPECT_LT((s.inertial_velocity() - Vec3(2 + 0.2 * t, 0, -0.1 * t)).norm(), 1e-12);
    const EulerAngles e = s.euler();
    EXPECT_NEAR(e.yaw, 0.02 * t * t, 1e-12);
    EXPECT_NEAR(e.pitch, 0.1 - 0.01 * t, 1e-12);
    EXPECT_NEAR(e.roll, 0.03 * t, 1e-12);
    const EulerAngles rates = euler_rates(e, s.velocity.tail<3>());
    EXPECT_NEAR(rates.yaw, 0.04 * t, 1e-12);
    EXPECT_NEAR(rates.pitch, -0.01, 1e-12);
    EXPECT_NEAR(rates.roll, 0.03, 1e-12);
  }
  expect_consistent(m, 1.1, 1e-8);
  expect_consistent(m, 4.6, 1e-8);
  EXPECT_THROW(m.state_at(6.0), InputError);
  EXPECT_THROW(TabulatedMotion({table[0]}), InputError);
  std::vector<TrajectorySample> unordered = {table[1], table[0]};
  EXPECT_THROW(TabulatedMotion{unordered}, InputError);
  // Two samples: linear motion.
  const TabulatedMotion two({table[0], table[2]});
  EXPECT_NEAR(two.state_at(0.75).position.x(), 0.5 * table[2].position.x(), 1e-12);
}

TEST(MotionSchedule, HoldThenReleaseSwitchesAfterTheReleaseTime) {
  BodyState start;
  start.velocity(0) = 3;
  const auto motion = std::make_shared<ConstantVelocityMotion>(0.0, start);
  const MotionSchedule held = MotionSchedule::hold_then_release(motion, 4.0);
  EXPECT_EQ(held.mode(0.0), MotionMode::prescribed);
  EXPECT_EQ(held.mode(4.0), MotionMode::prescribed);
  EXPECT_EQ(held.mode(4.0 + 1e-12), MotionMode::free);
  EXPECT_EQ(held.release_time(), 4.0);
  EXPECT_EQ(MotionSchedule::free().mode(0.0), MotionMode::free);
  EXPECT_EQ(MotionSchedule::free().motion(), nullptr);
  EXPECT_EQ(MotionSchedule::prescribed(motion).mode(1e9), MotionMode::prescribed);
  EXPECT_THROW(MotionSchedule::prescribed(nullptr), InputError);
  EXPECT_THROW(MotionSchedule::hold_then_release(motion, std::nan("")), InputError);
}

}  // namespace
}  // namespace oversea
