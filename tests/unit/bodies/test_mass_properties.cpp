// Mass matrix with CG offset (seed 2.1) and validation messages.
#include <gtest/gtest.h>

#include "bodies/MassProperties.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

MassProperties sample() {
  MassProperties p;
  p.mass = 2.0e6;
  p.centre_of_gravity = Vec3(0.5, -0.1, 0.3);
  p.inertia << 1e8, -2e6, -3e6, -2e6, 8e8, -1e6, -3e6, -1e6, 8.2e8;
  p.volume = 2.0e6 / 1025;
  p.centre_of_buoyancy = Vec3(0.5, 0, 0);
  return p;
}

std::string message_of(const MassProperties& p) {
  try {
    p.validate("sub");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MassProperties, MassMatrixHasTheSeedsLayout) {
  const MassProperties p = sample();
  const Mat6 m = rigid_body_mass_matrix(p);
  const Real mass = p.mass, xg = 0.5, yg = -0.1, zg = 0.3;
  Mat6 expected;
  expected << mass, 0, 0, 0, mass * zg, -mass * yg,  //
      0, mass, 0, -mass * zg, 0, mass * xg,          //
      0, 0, mass, mass * yg, -mass * xg, 0,          //
      0, -mass * zg, mass * yg, 1e8, -2e6, -3e6,     //
      mass * zg, 0, -mass * xg, -2e6, 8e8, -1e6,     //
      -mass * yg, mass * xg, 0, -3e6, -1e6, 8.2e8;
  EXPECT_LT((m - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(p.weight(), 2.0e6 * 9.80665, 1e-6);
  EXPECT_NEAR(p.buoyancy(), p.weight(), 1e-6);
}

TEST(MassProperties, ParallelAxisTheoremAboutTheCg) {
  MassProperties p;
  p.mass = 2;
  p.centre_of_gravity = Vec3(1, 0, 0);
  p.inertia = Vec3(1, 3, 3).asDiagonal();
  const Mat3 icg = p.inertia_about_cg();
  EXPECT_NEAR(icg(0, 0), 1, 1e-15);
  EXPECT_NEAR(icg(1, 1), 1, 1e-15);
  EXPECT_NEAR(icg(2, 2), 1, 1e-15);
  EXPECT_NO_THROW(p.validate("ball"));
  EXPECT_NO_THROW(sample().validate("sub"));
}

TEST(MassProperties, BadPropertiesThrowActionableInputErrors) {
  MassProperties p = sample();
  p.mass = -1;
  EXPECT_NE(message_of(p).find("body 'sub': mass must be positive"), std::string::npos);
  p = sample();
  p.inertia(0, 1) = 5e6;  // not symmetric
  EXPECT_NE(message_of(p).find("symmetric"), std::string::npos);
  p = sample();
  p.inertia(0, 0) = -1e8;  // not positive definite
  EXPECT_NE(message_of(p).find("positive definite"), std::string::npos);
  p = sample();
  p.inertia.diagonal() << 1e8, 1e8, 5e8;  // I1 + I2 < I3
  p.inertia(0, 1) = p.inertia(1, 0) = p.inertia(0, 2) = p.inertia(2, 0) = 0;
  p.inertia(1, 2) = p.inertia(2, 1) = 0;
  p.centre_of_gravity.setZero();
  EXPECT_NE(message_of(p).find("triangle inequality"), std::string::npos);
  p = sample();
  p.centre_of_gravity = Vec3(30, 0, 0);  // inertia about the origin too small for this CG
  EXPECT_NE(message_of(p).find("positive definite"), std::string::npos);
  p = sample();
  p.volume = -1;
  EXPECT_NE(message_of(p).find("displaced volume"), std::string::npos);
  p = sample();
  p.density = std::nan("");
  EXPECT_NE(message_of(p).find("density"), std::string::npos);
  p = sample();
  p.gravity = -9.81;
  EXPECT_NE(message_of(p).find("gravity"), std::string::npos);
}

TEST(MassProperties, ConstantScheduleReturnsTheSameProperties) {
  const MassSchedule s = constant_mass(sample());
  EXPECT_EQ(s(0.0).mass, sample().mass);
  EXPECT_EQ(s(123.0).centre_of_gravity, sample().centre_of_gravity);
}

}  // namespace
}  // namespace oversea
