// Right-hand side of M ṡ = f − b against the seed's component form (2.1),
// hydrostatics resolved with pitch and roll, kinematics (2.2a–c, quaternion),
// and the DOF mask in the explicit solve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bodies/Attitude.hpp"
#include "bodies/RigidBodyEquations.hpp"

namespace oversea {
namespace {

MassProperties random_body(std::mt19937& rng) {
  std::uniform_real_distribution<Real> u(-1, 1);
  MassProperties p;
  p.mass = 3 + u(rng);
  p.centre_of_gravity = Vec3(u(rng), u(rng), u(rng)) * 0.3;
  Mat3 a;
  for (int i = 0; i < 9; ++i)
    a(i / 3, i % 3) = u(rng);
  p.inertia = a * a.transpose() + 2 * Mat3::Identity();
  p.volume = 0.003 * (1 + 0.2 * u(rng));
  p.centre_of_buoyancy = Vec3(u(rng), u(rng), u(rng)) * 0.3;
  return p;
}

TEST(RigidBodyEquations, InertialCouplingMatchesTheSeedsComponents) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    const MassProperties pr = random_body(rng);
    Vec6 s;
    for (int i = 0; i < 6; ++i)
      s(i) = u(rng);
    const Real m = pr.mass, xg = pr.centre_of_gravity.x(), yg = pr.centre_of_gravity.y(),
               zg = pr.centre_of_gravity.z();
    const Real ix = pr.inertia(0, 0), iy = pr.inertia(1, 1), iz = pr.inertia(2, 2);
    const Real ixy = -pr.inertia(0, 1), iyz = -pr.inertia(1, 2), izx = -pr.inertia(0, 2);
    const Real uu = s(0), v = s(1), w = s(2), p = s(3), q = s(4), r = s(5);
    Vec6 seed;
    seed << m * (w * q - v * r - xg * (q * q + r * r) + yg * p * q + zg * p * r),
        m * (uu * r - w * p - yg * (r * r + p * p) + zg * q * r + xg * q * p),
        m * (v * p - uu * q - zg * (p * p + q * q) + xg * r * p + yg * r * q),
        // The thesis text prints "+ Izx pq" here; that breaks the cyclic
        // symmetry of the next two rows and ω × (I ω): a lost minus sign.
        (iz - iy) * q * r - izx * p * q + iyz * (r * r - q * q) + ixy * p * r +
            m * (yg * (v * p - uu * q) - zg * (uu * r - w * p)),
        (ix - iz) * r * p - ixy * q * r + izx * (p * p - r * r) + iyz * q * p +
            m * (zg * (w * q - v * r) - xg * (v * p - uu * q)),
        (iy - ix) * p * q - iyz * r * p + ixy * (q * q - p * p) + izx * r * q +
            m * (xg * (uu * r - w * p) - yg * (w * q - v * r));
    EXPECT_LT((inertial_coupling(pr, s) - seed).cwiseAbs().maxCoeff(), 1e-12) << trial;
  }
}

TEST(RigidBodyEquations, HydrostaticsMatchTheSeedsLoadVectorAtAnyAttitude) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> ang(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    const MassProperties pr = random_body(rng);
    const Real psi = 2 * ang(rng), th = ang(rng), ph = 2 * ang(rng);
    const Real w = pr.weight(), b = pr.buoyancy();
    const Vec3 g = pr.centre_of_gravity, c = pr.centre_of_buoyancy;
    const Real ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
    Vec6 seed;
    seed << -(w - b) * st, (w - b) * ct * sp, (w - b) * ct * cp,
        (g.y() * w - c.y() * b) * ct * cp - (g.z() * w - c.z() * b) * ct * sp,
        -(g.x() * w - c.x() * b) * ct * cp - (g.z() * w - c.z() * b) * st,
        (g.x() * w - c.x() * b) * ct * sp + (g.y() * w - c.y() * b) * st;
    const Vec6 f = hydrostatic_load(pr, quaternion_from_euler({psi, th, ph}));
    EXPECT_LT((f - seed).cwiseAbs().maxCoeff(), 1e-12) << trial;
  }
}

TEST(RigidBodyEquations, RightingMomentOfABodyWithCbAboveCg) {
  // Neutrally buoyant, CB 0.5 m above the CG: K = −B·BG·sin φ at roll φ, and
  // M = −B·BG·sin θ at pitch θ; no net force.
  MassProperties p;
  p.mass = 1000;
  p.inertia = Vec3(500, 2000, 2000).asDiagonal();
  p.volume = 1000 / p.density;
  p.centre_of_buoyancy = Vec3(0, 0, -0.5);
  const Real b = p.buoyancy();
  const Vec6 roll = hydrostatic_load(p, quaternion_from_euler({0.7, 0, 0.3}));
  EXPECT_NEAR(roll(3), -b * 0.5 * std::sin(0.3), 1e-9);
  EXPECT_LT(roll.head<3>().norm(), 1e-9);
  const Vec6 pitch = hydrostatic_load(p, quaternion_from_euler({0, 0.2, 0}));
  EXPECT_NEAR(pitch(4), -b * 0.5 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(pitch(3), 0, 1e-9);
  // Heavy by 10 %, pitched 90° bow down: the net weight acts along +x body.
  p.mass = 1100;
  const Vec6 down = hydrostatic_load(p, quaternion_from_euler({0, -std::numbers::pi / 2, 0}));
  EXPECT_NEAR(down(0), 100 * p.gravity, 1e-9);
  EXPECT_NEAR(down(2), 0, 1e-9);
}

TEST(RigidBodyEquations, KinematicsMatchSeedAndIntegrateToTheExactRotation) {
  const EulerAngles e{0.9, -0.4, 1.2};
  const Eigen::Quaterniond q = quaternion_from_euler(e);
  Vec6 s;
  s << 3, -0.5, 0.2, 0.1, -0.05, 0.02;
  const Real ct = std::cos(e.pitch), st = std::sin(e.pitch), cp = std::cos(e.roll),
             sp = std::sin(e.roll), cy = std::cos(e.yaw), sy = std::sin(e.yaw);
  const Real u = s(0), v = s(1), w = s(2);
  const Vec3 seed(u * ct * cy + v * (sp * st * cy - cp * sy) + w * (sp * sy + cp * st * cy),
                  u * ct * sy + v * (cp * cy + sp * st * sy) + w * (cp * st * sy - sp * cy),
                  -u * st + v * ct * sp + w * ct * cp);
  EXPECT_LT((position_rate(q, s) - seed).norm(), 1e-14);

  // q̇ = ½ q ⊗ ω integrated by RK4 at constant ω gives q ⊗ exp(½ω t).
  const Vec3 omega(0.4, -0.3, 0.8);
  Vec4 y(q.w(), q.x(), q.y(), q.z());
  const auto f = [&](const Vec4& c) {
    return quaternion_rate(Eigen::Quaterniond(c(0), c(1), c(2), c(3)), omega);
  };
  const Real h = 0.01;
  for (int i = 0; i < 200; ++i) {
    const Vec4 k1 = f(y), k2 = f(y + h / 2 * k1), k3 = f(y + h / 2 * k2), k4 = f(y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Quaterniond exact =
      q * Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * 2.0, omega.normalized()));
  EXPECT_LT(rotation_angle_between(Eigen::Quaterniond(y(0), y(1), y(2), y(3)), exact), 1e-9);
}

TEST(RigidBodyEquations, ExplicitAccelerationSolvesTheFreeRowsAndFixesTheOthers) {
  std::mt19937 rng(3);
  const MassProperties p = random_body(rng);
  const Mat6 m = rigid_body_mass_matrix(p);
  const Eigen::Quaterniond q = quaternion_from_euler({0.1, 0.2, -0.3});
  Vec6 s, load;
  s << 1, 0.2, -0.1, 0.3, -0.2, 0.1;
  load << 0.5, -1, 2, 0.3, -0.4, 0.2;
  const Vec6 a = rigid_body_acceleration(m, p, s, q, load, DofMask::all_free());
  EXPECT_LT(equation_imbalance(p, s, a, q, load).norm(), 1e-12);
  const DofMask mask = DofMask::surge_heave_pitch();
  const Vec6 am = rigid_body_acceleration(m, p, s, q, load, mask);
  EXPECT_EQ(am(1), 0.0);
  EXPECT_EQ(am(3), 0.0);
  EXPECT_EQ(am(5), 0.0);
  const Vec6 r = equation_imbalance(p, s, am, q, load);
  EXPECT_LT(std::abs(r(0)) + std::abs(r(2)) + std::abs(r(4)), 1e-12);
  EXPECT_GT(std::abs(r(1)) + std::abs(r(3)) + std::abs(r(5)), 1e-3);  // constraint loads
}

}  // namespace
}  // namespace oversea
