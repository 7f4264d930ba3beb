// Propeller model (seed A.4–A.8): revolutions from the commanded speed,
// the incidence-dependent wake, thrust and torque against hand values, and
// self-propulsion at J = J_bs.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/Propeller.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

// Illustrative open-water polynomials (Watt's 8th-order fits are not public).
PropellerOptions propeller() {
  PropellerOptions o;
  o.diameter = 5;
  o.thrust_coefficients = {0.60, -0.35, -0.05};
  o.torque_coefficients = {0.11, -0.05, -0.01};
  return o;
}

Vec6 surge(Real u) {
  Vec6 s = Vec6::Zero();
  s(0) = u;
  return s;
}

TEST(Propeller, ThrustAndTorqueAtSelfPropulsionMatchHandValues) {
  const Propeller prop(propeller());
  // n = u_c / (J_bs D) = 6 / (1.1 · 5) (A.8).
  EXPECT_NEAR(prop.revolutions(6), 1.0909090909090908, 1e-15);
  // At u = u_c, Θ = 0: J_m = u/(nD) = J_bs.
  EXPECT_NEAR(prop.advance_ratio(surge(6), prop.revolutions(6)), 1.1, 1e-14);
  const Vec6 f = prop.load(surge(6), 6);
  // X = ρ n² D⁴ (1−t) K_T(1.1), K_T(1.1) = 0.6 − 0.385 − 0.0605 = 0.1545.
  EXPECT_NEAR(f(0), 102029.94855371898, 1e-7);
  // K = −ρ n² D⁵ K_Q(1.1), K_Q(1.1) = 0.11 − 0.055 − 0.0121 = 0.0429: the
  // reaction of a positive torque coefficient is a negative roll moment.
  EXPECT_NEAR(f(3), -163534.09090909085, 1e-7);
  EXPECT_LT(f(3), 0);
  EXPECT_EQ(f(1), 0.0);
  EXPECT_EQ(f(2), 0.0);
  EXPECT_EQ(f(4), 0.0);
  EXPECT_EQ(f(5), 0.0);
  EXPECT_EQ(prop.load(surge(6), 0).norm(), 0.0);  // stopped
}

TEST(Propeller, WakeFadesWithIncidence) {
  const Propeller prop(propeller());
  const Real n = prop.revolutions(6);
  Vec6 s = surge(6);
  s(2) = 0.6;  // Θ = atan(0.1)
  EXPECT_NEAR(Propeller::incidence(s), 0.09966865249116204, 1e-15);
  // J_m = u (1 − 0.31 e^{−(3.4 Θ)^1.18}) / (n D (1 − 0.31)).
  EXPECT_NEAR(prop.advance_ratio(s, n), 1.2202802723082682, 1e-13);
  // Rises monotonically with Θ, towards u/(nD(1 − w_T0)).
  Real last = 0;
  for (Real w : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 30.0}) {
    s(2) = w;
    const Real j = prop.advance_ratio(s, n) / (6 / (n * 5));
    EXPECT_GT(j, last);
    last = j;
  }
  EXPECT_NEAR(last, 1 / 0.69, 2e-3);
  // Sway and heave enter only through √(v² + w²).
  Vec6 a = surge(6), b = surge(6);
  a(1) = 0.6;
  b(2) = -0.6;
  EXPECT_DOUBLE_EQ(prop.advance_ratio(a, n), prop.advance_ratio(b, n));
}

TEST(Propeller, SelfPropulsionAdvanceRatioBalancesTheResistance) {
  // Resistance 250 kN at 6 m/s, ∝ u².
  const Real resistance = 250e3, speed = 6;
  const Real j_bs = Propeller::self_propulsion_advance_ratio(propeller(), resistance, speed);
  std::printf("J_bs for 250 kN at 6 m/s: %.10f\n", j_bs);
  PropellerOptions o = propeller();
  o.self_propulsion_advance_ratio = j_bs;
  const Propeller prop(o);
  EXPECT_NEAR(prop.load(surge(speed), speed)(0) / resistance, 1.0, 1e-12);
  // R ∝ u²: the same J_bs holds at 3 m/s (why A.8 can set n ∝ u_c).
  EXPECT_NEAR(Propeller::self_propulsion_advance_ratio(propeller(), resistance / 4, 3), j_bs,
              1e-12);
  EXPECT_NEAR(prop.load(surge(3), 3)(0), resistance / 4, 1e-6);
  // Above the commanded speed, thrust falls below the resistance (stable).
  EXPECT_LT(prop.load(surge(6.5), 6)(0), resistance * (6.5 * 6.5) / 36);
}

TEST(Propeller, ClipsTheAdvanceRatioToTheFitsRange) {
  PropellerOptions o = propeller();
  o.max_advance_ratio = 1.5;
  const Propeller prop(o);
  // u_c = 1 m/s at u = 6 m/s: J_m = 6.6, outside the fit; evaluated at 1.5.
  const Real n = prop.revolutions(1);
  const Vec6 f = prop.load(surge(6), 1);
  EXPECT_NEAR(f(0), 1025 * n * n * 625 * 0.8662 * prop.thrust_coefficient(1.5), 1e-9);
  EXPECT_NEAR(f(3), -1025 * n * n * 3125 * prop.torque_coefficient(1.5), 1e-9);
  // Astern (u < 0): J clipped at 0, bollard-pull thrust.
  EXPECT_NEAR(prop.load(surge(-1), 6)(0),
              1025 * std::pow(prop.revolutions(6), 2) * 625 * 0.8662 * 0.60, 1e-9);
}

TEST(Propeller, RejectsBadOptions) {
  PropellerOptions o = propeller();
  o.thrust_coefficients.clear();
  try {
    Propeller p(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thrust_coefficients"), std::string::npos);
  }
  o = propeller();
  o.wake_fraction = 1;
  EXPECT_THROW(Propeller{o}, InputError);
  o = propeller();
  o.diameter = -1;
  EXPECT_THROW(Propeller{o}, InputError);
  o = propeller();
  o.thrust_coefficients = {-0.1, 0.01};  // no positive thrust below J = 10
  EXPECT_THROW(Propeller::self_propulsion_advance_ratio(o, 250e3, 6), NumericalError);
}

}  // namespace
}  // namespace oversea
