// Quaternion ↔ Euler conversion in the seed's yaw–pitch–roll order, including
// near and at θ = ±90°, and the Euler-rate relations 2.2d–f.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/Attitude.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

Mat3 seed_rotation(Real psi, Real theta, Real phi) {
  // Direction cosines of seed 2.2a–c (columns are body axes in inertial axes).
  const Real cps = std::cos(psi), sps = std::sin(psi), cth = std::cos(theta), sth = std::sin(theta),
             cph = std::cos(phi), sph = std::sin(phi);
  Mat3 r;
  r << cth * cps, sph * sth * cps - cph * sps, sph * sps + cph * sth * cps,  //
      cth * sps, cph * cps + sph * sth * sps, cph * sth * sps - sph * cps,   //
      -sth, cth * sph, cth * cph;
  return r;
}

TEST(Attitude, QuaternionFromEulerIsTheSeedsRotation) {
  for (Real psi : {-2.5, 0.0, 0.7, 3.0})
    for (Real theta : {-1.2, 0.0, 0.4, 1.5})
      for (Real phi : {-3.0, -0.3, 0.0, 2.0}) {
        const Mat3 r = quaternion_from_euler({psi, theta, phi}).toRotationMatrix();
        EXPECT_LT((r - seed_rotation(psi, theta, phi)).cwiseAbs().maxCoeff(), 1e-15);
      }
  // Yaw 90° turns the bow (body x) East (inertial y0).
  const Vec3 bow = quaternion_from_euler({pi / 2, 0, 0}) * Vec3::UnitX();
  EXPECT_LT((bow - Vec3::UnitY()).norm(), 1e-15);
  // Pitch 30° bow up moves the bow to negative z0 (up).
  const Vec3 up = quaternion_from_euler({0, pi / 6, 0}) * Vec3::UnitX();
  EXPECT_NEAR(up.z(), -0.5, 1e-15);
}

TEST(Attitude, EulerRoundTripIncludingNearNinetyDegreesPitch) {
  Real worst = 0;
  for (Real psi : {-3.1, -1.0, 0.0, 0.5, 3.1})
    for (Real phi : {-3.1, -0.7, 0.0, 0.2, 3.1})
      for (Real theta : {-pi / 2 + 1e-6, -1.3, -0.2, 0.0, 0.9, pi / 2 - 1e-4, pi / 2 - 1e-6}) {
        const EulerAngles e = euler_from_quaternion(quaternion_from_euler({psi, theta, phi}));
        // Angle error grows like 1e-16 / cos θ near the pole.
        const Real tol = 1e-14 / std::cos(theta);
        EXPECT_NEAR(e.pitch, theta, 1e-14);
        EXPECT_NEAR(e.yaw, psi, tol) << psi << " " << theta << " " << phi;
        EXPECT_NEAR(e.roll, phi, tol) << psi << " " << theta << " " << phi;
        worst = std::max({worst, std::abs(e.yaw - psi), std::abs(e.roll - phi)});
      }
  EXPECT_LT(worst, 1e-8);
}

TEST(Attitude, AtNinetyDegreesPitchTheRotationIsReproducedWithZeroRoll) {
  for (Real theta : {pi / 2, -pi / 2})
    for (Real psi : {-2.0, 0.3})
      for (Real phi : {-0.4, 1.1}) {
        const Eigen::Quaterniond q = quaternion_from_euler({psi, theta, phi});
        const EulerAngles e = euler_from_quaternion(q);
        EXPECT_NEAR(e.pitch, theta, 1e-7);
        EXPECT_EQ(e.roll, 0.0);
        // Only ψ − φ (θ = +90°) or ψ + φ (θ = −90°) is defined.
        const Real combined = theta > 0 ? psi - phi : psi + phi;
        EXPECT_NEAR(std::remainder(e.yaw - combined, 2 * pi), 0.0, 1e-7);
        EXPECT_LT(rotation_angle_between(q, quaternion_from_euler(e)), 1e-7);
      }
}

TEST(Attitude, RotationAngleBetweenIgnoresQuaternionSign) {
  const Eigen::Quaterniond a = quaternion_from_euler({0.3, -0.2, 0.9});
  const Eigen::Quaterniond b =
      a * Eigen::Quaterniond(Eigen::AngleAxisd(0.25, Vec3(1, 2, 3).normalized()));
  EXPECT_NEAR(rotation_angle_between(a, b), 0.25, 1e-14);
  const Eigen::Quaterniond minus_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(rotation_angle_between(a, minus_b), 0.25, 1e-14);
  EXPECT_NEAR(rotation_angle_between(a, a), 0.0, 1e-15);
  // Tiny angles keep their relative accuracy.
  const Eigen::Quaterniond c = a * Eigen::Quaterniond(Eigen::AngleAxisd(1e-9, Vec3::UnitY()));
  EXPECT_NEAR(rotation_angle_between(a, c), 1e-9, 1e-16);
}

TEST(Attitude, EulerRatesMatchFiniteDifferencesAndInvert) {
  const EulerAngles e{0.4, -0.6, 0.8};
  const Vec3 w(0.3, -0.2, 0.5);
  const EulerAngles rates = euler_rates(e, w);
  // Finite difference: rotate by the body rates for a short time.
  const Real h = 1e-6;
  const Eigen::Quaterniond q = quaternion_from_euler(e);
  const auto at = [&](Real t) {
    return euler_from_quaternion(
        q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized())));
  };
  const EulerAngles p = at(h), m = at(-h);
  EXPECT_NEAR(rates.yaw, (p.yaw - m.yaw) / (2 * h), 1e-8);
  EXPECT_NEAR(rates.pitch, (p.pitch - m.pitch) / (2 * h), 1e-8);
  EXPECT_NEAR(rates.roll, (p.roll - m.roll) / (2 * h), 1e-8);
  EXPECT_LT((body_rates_from_euler_rates(e, rates) - w).norm(), 1e-14);
}

}  // namespace
}  // namespace oversea
