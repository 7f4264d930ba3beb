// Second order in Δt for Newton and relaxed fixed point: a heave oscillator
// with added mass (analytic) and a nonlinear 6-DOF body with CG offset,
// hydrostatics, added mass and damping (classical RK4 reference at tiny Δt);
// torque-free rotation conserves energy and inertial angular momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "BodyTestSupport.hpp"
#include "bodies/RigidBodyEquations.hpp"

namespace oversea {
namespace {

using test::HeaveOscillator;
using test::observed_orders;
using test::tight_options;

Real heave_error(const std::string& corrector, Real dt, Real t_end) {
  const HeaveOscillator h;
  IntegratorOptions o = tight_options(corrector);
  o.newton_derivatives = h.derivatives();
  Bdf2PredictorCorrector body("heave", constant_mass(h.properties()), DofMask(), o);
  body.initialise(0, h.initial());
  const int n = static_cast<int>(std::lround(t_end / dt));
  const LoadFunction load = h.load();
  for (int i = 0; i < n; ++i)
    body.advance(dt, load);
  const auto [z, w] = h.exact(t_end);
  const Real w0 = std::sqrt(h.stiffness / (h.mass + h.added_mass));
  return std::abs(body.state().position.z() - z) + std::abs(body.state().velocity(2) - w) / w0;
}

TEST(Bdf2Accuracy, HeaveOscillatorWithAddedMassIsSecondOrder) {
  for (const std::string corrector : {"newton", "relaxed-fixed-point"}) {
    std::vector<Real> errors;
    for (Real dt : {0.1, 0.05, 0.025, 0.0125})
      errors.push_back(heave_error(corrector, dt, 5.0));
    const std::vector<Real> p = observed_orders(errors);
    std::printf("heave %s: errors %.3e %.3e %.3e %.3e orders %.3f %.3f %.3f\n", corrector.c_str(),
                errors[0], errors[1], errors[2], errors[3], p[0], p[1], p[2]);
    for (Real order : p)
      EXPECT_GE(order, 1.9) << corrector;
    EXPECT_LT(errors.back(), 1e-4);  // and the answer is right, not just convergent
  }
}

// Nonlinear 6-DOF body: CG offset, full inertia, 2 % buoyant with the CB off
// the CG, added mass larger than the mass in sway and heave, linear and
// quadratic damping.
struct Body6 {
  MassProperties p;
  Mat6 added = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
  Body6() {
    p.mass = 2;
    p.centre_of_gravity = Vec3(0.05, 0.02, 0.1);
    p.inertia << 1.2, -0.05, 0.02, -0.05, 2.0, -0.03, 0.02, -0.03, 2.5;
    p.volume = 1.02 * p.mass / p.density;
    p.centre_of_buoyancy = Vec3(0.1, 0, 0);
    p.gravity = 1.0;  // keeps the motion gentle over the test interval
    Vec6 a;
    a << 0.2, 2.26, 2.26, 0.1, 1.0, 1.0;
    added = a.asDiagonal();
    Vec6 d;
    d << -0.1, -0.5, -0.5, -0.2, -0.4, -0.4;
    damping = d.asDiagonal();
  }
  Vec6 load(const Vec6& s, const Vec6& sdot) const {
    Vec6 f = -added * sdot + damping * s;
    f(0) -= 0.3 * std::abs(s(0)) * s(0);
    return f;
  }
  BodyState initial() const {
    BodyState s;
    s.position = Vec3(1, -2, 30);
    s.attitude = quaternion_from_euler({0.1, 0.2, 0.3});
    s.velocity << 1, 0.2, -0.1, 0.3, -0.2, 0.5;
    return s;
  }
  // Explicit rates for RK4: (M + M_A) ṡ = f − b + D s − quadratic drag.
  Vec13 rates(const Vec13& y) const {
    const Eigen::Quaterniond q = attitude_of(y);
    const Vec6 s = y.head<6>();
    Vec6 rhs = hydrostatic_load(p, q) - inertial_coupling(p, s) + load(s, Vec6::Zero());
    Vec13 r;
    r.head<6>() = (rigid_body_mass_matrix(p) + added).partialPivLu().solve(rhs);
    r.segment<3>(6) = position_rate(q, s);
    r.tail<4>() = quaternion_rate(q, s.tail<3>());
    return r;
  }
  Vec13 rk4(Real t_end, int n) const {
    Vec13 y = pack_state(initial());
    const Real h = t_end / n;
    for (int i = 0; i < n; ++i) {
      const Vec13 k1 = rates(y), k2 = rates(y + h / 2 * k1), k3 = rates(y + h / 2 * k2),
                  k4 = rates(y + h * k3);
      y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return y;
  }
};

Real state_error(const BodyState& s, const Vec13& ref) {
  const BodyState r = unpack_state(ref, Vec6::Zero());
  return std::max({(s.velocity - r.velocity).cwiseAbs().maxCoeff(),
                   (s.position - r.position).cwiseAbs().maxCoeff(),
                   rotation_angle_between(s.attitude, r.attitude)});
}

TEST(Bdf2Accuracy, NonlinearSixDofBodyIsSecondOrderAgainstRk4) {
  const Body6 b;
  const Real t_end = 4;
  const Vec13 ref = b.rk4(t_end, 40000);
  // RK4 itself is converged: halving its step changes nothing that matters.
  EXPECT_LT(state_error(unpack_state(b.rk4(t_end, 20000), Vec6::Zero()), ref), 1e-12);
  for (const std::string corrector : {"newton", "relaxed-fixed-point"}) {
    IntegratorOptions o = tight_options(corrector);
    o.newton_derivatives.added_mass = b.added;
    o.newton_derivatives.damping = b.damping;
    std::vector<Real> errors;
    int most_correctors = 0;
    for (Real dt : {0.04, 0.02, 0.01, 0.005}) {
      Bdf2PredictorCorrector body("six-dof", constant_mass(b.p), DofMask(), o);
      body.initialise(0, b.initial());
      const LoadFunction load = [&b](Real, const BodyState& s) {
        return b.load(s.velocity, s.acceleration);
      };
      const int n = static_cast<int>(std::lround(t_end / dt));
      for (int i = 0; i < n; ++i)
        most_correctors = std::max(most_correctors, body.advance(dt, load).iteration);
      EXPECT_NEAR(body.state().attitude.norm(), 1.0, 1e-15);
      errors.push_back(state_error(body.state(), ref));
    }
    const std::vector<Real> p = observed_orders(errors);
    std::printf("6-DOF %s: errors %.3e %.3e %.3e %.3e orders %.3f %.3f %.3f, max correctors %d\n",
                corrector.c_str(), errors[0], errors[1], errors[2], errors[3], p[0], p[1], p[2],
                most_correctors);
    for (Real order : p)
      EXPECT_GE(order, 1.9) << corrector;
    EXPECT_LT(errors.back(), 1e-3);
  }
}

TEST(Bdf2Accuracy, VariableStepBdf2StaysSecondOrder) {
  // Steps alternating Δt and 1.5 Δt exercise the variable-step coefficients.
  const HeaveOscillator h;
  IntegratorOptions o = tight_options("newton");
  o.newton_derivatives = h.derivatives();
  std::vector<Real> errors;
  for (Real dt : {0.08, 0.04, 0.02, 0.01}) {
    Bdf2PredictorCorrector body("heave", constant_mass(h.properties()), DofMask(), o);
    body.initialise(0, h.initial());
    const LoadFunction load = h.load();
    for (int i = 0; body.time() < 5 - 1e-9; ++i)
      body.advance(std::min((i % 2 ? 1.5 : 1.0) * dt, 5 - body.time()), load);
    const auto [z, w] = h.exact(5);
    errors.push_back(std::abs(body.state().position.z() - z) +
                     std::abs(body.state().velocity(2) - w));
  }
  const std::vector<Real> p = observed_orders(errors);
  std::printf("variable step: orders %.3f %.3f %.3f\n", p[0], p[1], p[2]);
  for (Real order : p)
    EXPECT_GE(order, 1.9);
}

TEST(Bdf2Accuracy, TorqueFreeAsymmetricBodyConservesEnergyAndAngularMomentum) {
  // Principal moments 1, 2, 3 rotated off the body axes (products of inertia
  // non-zero); spin mostly about the major axis with wobble.
  MassProperties p = test::neutral_body(1, Vec3(1, 2, 3));
  const Mat3 r = quaternion_from_euler({0.3, -0.2, 0.5}).toRotationMatrix();
  p.inertia = r * p.inertia * r.transpose();
  BodyState s;
  s.velocity.tail<3>() = Vec3(0.4, 0.3, 1.0);
  const auto energy = [&](const BodyState& b) {
    const Vec3 w = b.velocity.tail<3>();
    return 0.5 * w.dot(p.inertia * w);
  };
  const auto momentum = [&](const BodyState& b) {
    return Vec3(b.attitude * (p.inertia * Vec3(b.velocity.tail<3>())));
  };
  const Real e0 = energy(s);
  const Vec3 h0 = momentum(s);
  const Real period = 2 * 3.14159265 / Vec3(0.4, 0.3, 1.0).norm();
  const Real t_end = 200;  // ≈ 36 rotation periods
  const LoadFunction no_load = [](Real, const BodyState&) { return Vec6::Zero(); };
  std::vector<Real> de, dh;
  BodyState last;
  for (Real dt : {0.01, 0.005}) {
    Bdf2PredictorCorrector body("spinner", constant_mass(p), DofMask(), tight_options("newton"));
    body.initialise(0, s);
    Real e_err = 0, h_err = 0;
    for (int i = 0; i < static_cast<int>(std::lround(t_end / dt)); ++i) {
      body.advance(dt, no_load);
      e_err = std::max(e_err, std::abs(energy(body.state()) - e0) / e0);
      h_err = std::max(h_err, (momentum(body.state()) - h0).norm() / h0.norm());
    }
    std::printf("torque-free over %.0f periods, dt = %.3f: max |dE|/E %.3e, max |dH|/|H| %.3e\n",
                t_end / period, dt, e_err, h_err);
    de.push_back(e_err);
    dh.push_back(h_err);
    last = body.state();
  }
  // BDF2 is dissipative, not symplectic: the drift is a second-order error.
  EXPECT_LT(de[0], 1e-4);
  EXPECT_LT(dh[0], 1e-4);
  EXPECT_GT(de[0] / de[1], 3.5);
  EXPECT_GT(dh[0] / dh[1], 3.5);
  EXPECT_NEAR(last.attitude.norm(), 1.0, 1e-15);
  EXPECT_GT(last.velocity.tail<3>().cwiseAbs().minCoeff(), 0);  // it did tumble
}

}  // namespace
}  // namespace oversea
