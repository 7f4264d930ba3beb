// Corrector convergence (Newton with a mis-scaled Jacobian, relaxed and plain
// fixed point, seed 3.8–3.12 and appendix B), hydrostatic free decay, the DOF
// mask inside the integrator, the predict/correct/accept API and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "BodyTestSupport.hpp"
#include "bodies/NewtonCorrector.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

using test::HeaveOscillator;

struct Convergence {
  int iterations = 0;
  Real last_ratio = 0;  // |Δẇ_j| / |Δẇ_{j−1}| at the end
  bool converged = false;
};

// One step of the heave oscillator from a moving state, correcting until the
// acceleration increment is below 1e-12 (or 60 correctors).
Convergence one_step(IntegratorOptions o, const HeaveOscillator& h) {
  o.max_correctors = 60;
  o.position_tolerance = o.angle_tolerance = o.velocity_tolerance = 1e-300;
  Bdf2PredictorCorrector body("heave", constant_mass(h.properties()), DofMask(), o);
  BodyState s = h.initial();
  s.velocity(2) = 0.5;
  body.initialise(0, s);
  const LoadFunction load = h.load();
  body.advance(0.05, load);  // BDF1 start-up step; the next is BDF2
  body.predict(0.05);
  Convergence c;
  Real previous = 0;
  for (int j = 0; j < 60; ++j) {
    const CorrectorReport r = body.correct(load(body.time(), body.state()));
    c.iterations = r.iteration;
    if (previous > 0)
      c.last_ratio = r.acceleration_increment / previous;
    previous = r.acceleration_increment;
    if (r.acceleration_increment < 1e-12) {
      c.converged = true;
      break;
    }
  }
  return c;
}

TEST(Correctors, NewtonConvergesWithTheJacobianEstimateHalvedOrDoubled) {
  const HeaveOscillator h;
  IntegratorOptions o;
  for (Real scale : {0.5, 1.0, 2.0}) {
    o.newton_derivatives = h.derivatives().scaled(scale);
    const Convergence c = one_step(o, h);
    // Linear contraction 1 − J_true/J_approx with J = m + s(m_a − βD): the
    // spring (a position derivative) is left out of the estimate on purpose.
    const Real beta = 2.0 / 3.0 * 0.05;
    const Real exact = h.mass + h.added_mass + beta * h.damping;
    const Real approx = h.mass + scale * (h.added_mass + beta * h.damping);
    std::printf(
        "Newton, hydrodynamic Jacobian x%.1f: %d iterations to 1e-12, ratio %.3f "
        "(predicted %.3f)\n",
        scale, c.iterations, c.last_ratio, std::abs(1 - exact / approx));
    EXPECT_TRUE(c.converged) << scale;
    if (scale == 1.0) {
      EXPECT_LE(c.iterations, 5);
    } else {
      EXPECT_LE(c.iterations, 35);
      EXPECT_NEAR(c.last_ratio, std::abs(1 - exact / approx), 0.03) << scale;
    }
  }
}

TEST(Correctors, RelaxedFixedPointConvergesAndPlainFixedPointDiverges) {
  // Appendix B: added mass / mass = 1.13 > 1.
  const HeaveOscillator h;
  IntegratorOptions o;
  o.corrector = "relaxed-fixed-point";
  o.fixed_point.relaxation = o.fixed_point.initial_relaxation = 0.5;
  const Convergence relaxed = one_step(o, h);
  std::printf("relaxed fixed point gamma 0.5: %d iterations to 1e-12, ratio %.3f\n",
              relaxed.iterations, relaxed.last_ratio);
  EXPECT_TRUE(relaxed.converged);
  EXPECT_LE(relaxed.iterations, 12);
  // Contraction |1 − γ(1 + λ)| with λ = (m_a + βc + β²k)/m (appendix B).
  const Real lambda =
      (h.added_mass + 2.0 / 3.0 * 0.05 * h.damping + std::pow(2.0 / 3.0 * 0.05, 2) * h.stiffness) /
      h.mass;
  EXPECT_NEAR(relaxed.last_ratio, std::abs(1 - 0.5 * (1 + lambda)), 0.03);
  // Relaxing the kinematic rows too (3.8 as written) converges, at 1 − γ.
  o.fixed_point.relax_kinematics = true;
  const Convergence literal = one_step(o, h);
  std::printf(
      "relaxed fixed point gamma 0.5, kinematic rows relaxed too: %d iterations, "
      "ratio %.3f\n",
      literal.iterations, literal.last_ratio);
  EXPECT_TRUE(literal.converged);
  EXPECT_NEAR(literal.last_ratio, 0.5, 0.03);
  o.fixed_point.relax_kinematics = false;

  o.fixed_point.relaxation = o.fixed_point.initial_relaxation = 1.0;
  const Convergence plain = one_step(o, h);
  const Real beta = 2.0 / 3.0 * 0.05;
  const Real growth = (h.added_mass + beta * h.damping + beta * beta * h.stiffness) / h.mass;
  std::printf("plain fixed point: growth ratio %.4f (predicted %.4f)\n", plain.last_ratio, growth);
  EXPECT_FALSE(plain.converged);
  EXPECT_GT(plain.last_ratio, 1.0);
  EXPECT_NEAR(plain.last_ratio, growth, 0.01);

  // With the mass larger than the added mass, plain fixed point converges.
  HeaveOscillator light = h;
  light.added_mass = 0.5;
  const Convergence ok = one_step(o, light);
  EXPECT_TRUE(ok.converged);

  // advance() reports the divergence as a numerical failure when asked to.
  o.max_correctors = 10;
  o.require_convergence = true;
  Bdf2PredictorCorrector body("heave", constant_mass(h.properties()), DofMask(), o);
  body.initialise(0, h.initial());
  try {
    body.advance(0.05, h.load());
    FAIL() << "no exception";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("relaxed-fixed-point corrector did not converge"),
              std::string::npos);
  }
}

TEST(Correctors, RelaxationRampsFromTheInitialValue) {
  RelaxedFixedPointOptions o;
  o.initial_relaxation = 0.1;
  o.relaxation = 0.5;
  o.ramp_iterations = 4;
  const RelaxedFixedPoint fp(o);
  EXPECT_NEAR(fp.relaxation(0), 0.1, 1e-15);
  EXPECT_NEAR(fp.relaxation(2), 0.3, 1e-15);
  EXPECT_NEAR(fp.relaxation(4), 0.5, 1e-15);
  EXPECT_NEAR(fp.relaxation(9), 0.5, 1e-15);
  EXPECT_EQ(fp.name(), "relaxed-fixed-point");
  o.relaxation = 0;
  EXPECT_THROW(RelaxedFixedPoint{o}, InputError);
}

TEST(Hydrostatics, RollFreeDecayMatchesFrequencyAndDampingAndReturnsToLevel) {
  // Neutrally buoyant, CB 0.1 m above the CG: K = −B·BG·sin φ − c p − K_ṗ ṗ.
  MassProperties p = test::neutral_body(1000, Vec3(400, 3000, 3000));
  p.centre_of_buoyancy = Vec3(0, 0, -0.1);
  const Real ix = 400, kpdot = 100, c = 60, bg = 0.1;
  const Real stiffness = p.buoyancy() * bg;
  const Real w0 = std::sqrt(stiffness / (ix + kpdot));
  const Real zeta = c / (2 * std::sqrt(stiffness * (ix + kpdot)));
  const Real wd = w0 * std::sqrt(1 - zeta * zeta);
  IntegratorOptions o = test::tight_options("newton");
  o.newton_derivatives.added_mass(3, 3) = kpdot;
  o.newton_derivatives.damping(3, 3) = -c;
  Bdf2PredictorCorrector body("roller", constant_mass(p), DofMask(), o);
  BodyState s;
  const Real phi0 = 1.0 * std::numbers::pi / 180;
  s.attitude = quaternion_from_euler({0, 0, phi0});
  body.initialise(0, s);
  const LoadFunction load = [&](Real, const BodyState& b) {
    Vec6 f = Vec6::Zero();
    f(3) = -kpdot * b.acceleration(3) - c * b.velocity(3);
    return f;
  };
  const Real period = 2 * std::numbers::pi / wd;
  const Real dt = period / 200;
  std::vector<Real> t{0}, phi{phi0};
  while (body.time() < 6 * period) {
    body.advance(dt, load);
    t.push_back(body.time());
    phi.push_back(body.state().euler().roll);
  }
  // Downward zero crossings (linear interpolation) and peaks (parabola).
  std::vector<Real> crossings, peaks;
  for (std::size_t i = 1; i + 1 < phi.size(); ++i) {
    if (phi[i] > 0 && phi[i + 1] <= 0)
      crossings.push_back(t[i] + dt * phi[i] / (phi[i] - phi[i + 1]));
    if (phi[i] > phi[i - 1] && phi[i] >= phi[i + 1]) {
      const Real a = 0.5 * (phi[i - 1] - 2 * phi[i] + phi[i + 1]),
                 b = 0.5 * (phi[i + 1] - phi[i - 1]);
      peaks.push_back(phi[i] - b * b / (4 * a));
    }
  }
  ASSERT_GE(crossings.size(), 4u);
  ASSERT_GE(peaks.size(), 3u);
  const Real measured_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const Real decrement = std::log(peaks[0] / peaks[1]);
  std::printf(
      "roll free decay: period %.5f s (analytic %.5f), log decrement %.5f (analytic %.5f)\n",
      measured_period, period, decrement, zeta * w0 * period);
  EXPECT_NEAR(measured_period / period, 1.0, 2e-3);
  EXPECT_NEAR(decrement / (zeta * w0 * period), 1.0, 1e-2);
  // Returns to level; nothing else moved.
  for (int i = 0; i < 4000; ++i)
    body.advance(dt, load);
  EXPECT_LT(std::abs(body.state().euler().roll), 1e-3 * phi0);
  EXPECT_LT(body.state().position.norm(), 1e-12);
  EXPECT_LT(std::abs(body.state().euler().pitch) + std::abs(body.state().euler().yaw), 1e-12);
}

TEST(Integrator, FixedDofsKeepTheirVelocity) {
  MassProperties p = test::neutral_body(2, Vec3(1, 2, 2));
  p.centre_of_gravity = Vec3(0.1, 0.05, 0.1);
  p.inertia += p.mass * (p.centre_of_gravity.squaredNorm() * Mat3::Identity() -
                         p.centre_of_gravity * p.centre_of_gravity.transpose());
  IntegratorOptions o = test::tight_options("newton");
  Bdf2PredictorCorrector body("tanker", constant_mass(p), DofMask::surge_heave_pitch(), o);
  BodyState s;
  s.velocity << 3, 0.2, 0.1, 0.05, 0, 0.02;
  s.acceleration << 0, 1, 0, 1, 0, 1;  // ignored on fixed DOFs
  body.initialise(0, s);
  Vec6 push;
  push << 1, 2, 3, 0.4, 0.5, 0.6;
  const LoadFunction load = [&](Real, const BodyState&) { return push; };
  for (int i = 0; i < 50; ++i)
    body.advance(0.02, load);
  const BodyState& e = body.state();
  EXPECT_EQ(e.velocity(1), 0.2);
  EXPECT_EQ(e.velocity(3), 0.05);
  EXPECT_EQ(e.velocity(5), 0.02);
  EXPECT_EQ(e.acceleration(1), 0.0);
  EXPECT_GT(std::abs(e.velocity(0) - 3), 0.1);
  EXPECT_GT(std::abs(e.velocity(2) - 0.1), 0.1);
  EXPECT_GT(std::abs(e.velocity(4)), 0.1);
}

TEST(Integrator, PredictCorrectAcceptSequenceAndReports) {
  const HeaveOscillator h;
  IntegratorOptions o;
  o.newton_derivatives = h.derivatives();
  o.min_correctors = 2;
  o.max_correctors = 3;
  Bdf2PredictorCorrector body("heave", constant_mass(h.properties()), DofMask(), o);
  EXPECT_THROW(body.predict(0.1), std::logic_error);  // not initialised
  body.initialise(1.0, h.initial());
  EXPECT_THROW(body.correct(Vec6::Zero()), std::logic_error);
  EXPECT_THROW(body.accept_step(), std::logic_error);
  const BodyState predicted = body.predict(0.1);
  EXPECT_TRUE(body.step_pending());
  EXPECT_NEAR(body.time(), 1.1, 1e-15);
  EXPECT_EQ(predicted.position, h.initial().position);  // at rest, zero acceleration held
  EXPECT_THROW(body.predict(0.1), std::logic_error);
  CorrectorReport r = body.correct(h.load()(body.time(), body.state()));
  EXPECT_EQ(r.iteration, 1);
  EXPECT_GT(r.position_increment, 1e-4);  // the spring pulled it up
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(body.wants_more_correctors(r));
  Real previous = r.position_increment;
  while (body.wants_more_correctors(r)) {
    r = body.correct(h.load()(body.time(), body.state()));
    EXPECT_LT(r.position_increment, 0.05 * previous);  // seed: ~10x per Newton iteration
    previous = r.position_increment;
  }
  std::printf("Newton in the API test: %d correctors, last position increment %.2e m\n",
              r.iteration, r.position_increment);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.iteration, 2);
  EXPECT_LE(r.iteration, 3);
  body.accept_step();
  EXPECT_FALSE(body.step_pending());
  EXPECT_LT(body.state().position.z(), h.z0);
  EXPECT_THROW(body.correct(Vec6::Constant(std::nan(""))), std::logic_error);
  body.predict(0.1);
  EXPECT_THROW(body.correct(Vec6::Constant(std::nan(""))), NumericalError);
  // set_load_derivatives reaches the Newton corrector.
  body.set_load_derivatives(h.derivatives().scaled(3));
  EXPECT_EQ(body.options().newton_derivatives.added_mass(2, 2), 3 * h.added_mass);
  EXPECT_EQ(body.dof_mask().n_free(), 6);
  EXPECT_EQ(body.mass_properties().mass, h.mass);
  NewtonCorrector newton(h.derivatives());
  newton.set_load_derivatives(h.derivatives().scaled(2));
  EXPECT_EQ(newton.load_derivatives().damping(2, 2), -2 * h.damping);
  EXPECT_EQ(newton.name(), "newton");
}

TEST(Integrator, BadInputThrowsInputErrorWithAClearMessage) {
  const HeaveOscillator h;
  const auto message = [](const auto& f) -> std::string {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  Bdf2PredictorCorrector body("sub", constant_mass(h.properties()), DofMask(), IntegratorOptions{});
  body.initialise(0, h.initial());
  EXPECT_NE(message([&] { body.predict(0); }).find("body 'sub': time step must be positive"),
            std::string::npos);
  EXPECT_NE(message([&] { body.predict(-0.1); }).find("got -0.1"), std::string::npos);

  MassProperties negative = h.properties();
  negative.mass = -5;
  Bdf2PredictorCorrector heavy("sub", constant_mass(negative), DofMask(), IntegratorOptions{});
  EXPECT_NE(message([&] { heavy.initialise(0, h.initial()); }).find("mass must be positive"),
            std::string::npos);

  MassProperties flat = h.properties();
  flat.inertia(2, 2) = 0;
  Bdf2PredictorCorrector bad_inertia("sub", constant_mass(flat), DofMask(), IntegratorOptions{});
  EXPECT_NE(message([&] { bad_inertia.initialise(0, h.initial()); }).find("positive definite"),
            std::string::npos);

  // Mass properties that turn bad later (a ballast model) are caught at predict.
  const MassSchedule leaking = [&](Real t) {
    MassProperties p = h.properties();
    p.mass = 1 - t;
    return p;
  };
  Bdf2PredictorCorrector leak("sub", leaking, DofMask(), IntegratorOptions{});
  leak.initialise(0, h.initial());
  EXPECT_NE(message([&] { leak.predict(2); }).find("mass must be positive"), std::string::npos);

  IntegratorOptions o;
  o.corrector = "nweton";
  EXPECT_NE(message([&] {
              Bdf2PredictorCorrector("sub", constant_mass(h.properties()), DofMask(), o);
            }).find("unknown corrector 'nweton'; did you mean 'newton'?"),
            std::string::npos);
  o = IntegratorOptions{};
  o.max_correctors = 0;
  EXPECT_THROW(Bdf2PredictorCorrector("sub", constant_mass(h.properties()), DofMask(), o),
               InputError);
  o = IntegratorOptions{};
  o.position_tolerance = -1;
  EXPECT_THROW(Bdf2PredictorCorrector("sub", constant_mass(h.properties()), DofMask(), o),
               InputError);
  o = IntegratorOptions{};
  o.fixed_point.relaxation = 1.5;
  EXPECT_THROW(Bdf2PredictorCorrector("sub", constant_mass(h.properties()), DofMask(), o),
               InputError);
  EXPECT_THROW(Bdf2PredictorCorrector("sub", MassSchedule{}, DofMask(), IntegratorOptions{}),
               InputError);
  EXPECT_EQ(corrector_names().size(), 2u);
  EXPECT_EQ(make_corrector(IntegratorOptions{})->name(), "newton");
}

}  // namespace
}  // namespace oversea
