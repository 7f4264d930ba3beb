// A motion seen from a translating frame: relative position and velocity,
// the attitude unchanged.
#include "bodies/FrameRelativeMotion.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "bodies/ConstantVelocityMotion.hpp"
#include "bodies/HarmonicMotion.hpp"

namespace oversea {
namespace {

TEST(FrameRelativeMotion, PositionsAndVelocitiesBecomeRelative) {
  BodyState b0;
  b0.position = Vec3(1, 2, 3);
  b0.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  b0.velocity << 2, 0, 0, 0, 0, 0.1;  // forward along inertial +y, turning
  auto body = std::make_shared<ConstantVelocityMotion>(0.0, b0);
  BodyState f0;
  f0.position = Vec3(-5, 0, 0);
  f0.velocity << 0.5, 0, 0, 0, 0, 0;  // the frame moves along +x
  auto frame = std::make_shared<ConstantVelocityMotion>(0.0, f0);
  const FrameRelativeMotion relative(body, frame);
  for (const Real t : {0.0, 0.7, 2.0}) {
    const BodyState s = body->state_at(t), r = relative.state_at(t);
    EXPECT_NEAR((r.position - (s.position - Vec3(0.5 * t, 0, 0))).norm(), 0.0, 1e-12);
    EXPECT_NEAR((r.inertial_velocity() - (s.inertial_velocity() - Vec3(0.5, 0, 0))).norm(), 0.0,
                1e-12);
    EXPECT_NEAR(r.attitude.angularDistance(s.attitude), 0.0, 1e-12);
    EXPECT_EQ(r.velocity[5], s.velocity[5]);
  }
  EXPECT_THROW(FrameRelativeMotion(nullptr, frame), std::logic_error);
}

}  // namespace
}  // namespace oversea
