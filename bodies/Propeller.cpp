#include "bodies/Propeller.hpp"

#include <algorithm>
#include <cmath>

#include "bodies/FlowAngles.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

Real polynomial(const std::vector<Real>& c, Real x) {
  Real value = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it)
    value = value * x + *it;
  return value;
}

void require_positive(Real value, const char* name, const char* unit) {
  require_input(std::isfinite(value) && value > 0, std::string("propeller: ") + name +
                                                       " must be positive " + unit + ", got " +
                                                       std::to_string(value));
}

void require_polynomial(const std::vector<Real>& c, const char* name) {
  require_input(!c.empty(), std::string("propeller: ") + name +
                                " must be given (open-water polynomial, lowest order first)");
  for (std::size_t i = 0; i < c.size(); ++i)
    require_input(std::isfinite(c[i]), std::string("propeller: ") + name + "[" + std::to_string(i) +
                                           "] must be finite, got " + std::to_string(c[i]));
}

}  // namespace

void PropellerOptions::validate() const {
  require_positive(density, "density", "[kg/m³]");
  require_positive(diameter, "diameter", "[m]");
  require_positive(thrust_deduction_factor, "thrust_deduction_factor (1 - t)", "[-]");
  require_positive(wake_decay, "wake_decay (k)", "[1/rad]");
  require_positive(wake_exponent, "wake_exponent (gamma)", "[-]");
  require_positive(self_propulsion_advance_ratio, "self_propulsion_advance_ratio (J_bs)", "[-]");
  require_input(
      std::isfinite(wake_fraction) && wake_fraction >= 0 && wake_fraction < 1,
      "propeller: wake_fraction (w_T0) must be in [0, 1), got " + std::to_string(wake_fraction));
  require_input(
      !std::isnan(max_advance_ratio) && max_advance_ratio > 0,
      "propeller: max_advance_ratio must be positive, got " + std::to_string(max_advance_ratio));
  require_polynomial(thrust_coefficients, "thrust_coefficients");
  require_polynomial(torque_coefficients, "torque_coefficients");
}

Propeller::Propeller(const PropellerOptions& options) : m_options(options) {
  m_options.validate();
}

Real Propeller::revolutions(Real commanded_speed) const {
  return commanded_speed / (m_options.self_propulsion_advance_ratio * m_options.diameter);
}

Real Propeller::incidence(const Vec6& velocity) {
  return flow_angles(velocity).incidence;
}

Real Propeller::advance_ratio(const Vec6& velocity, Real revolutions) const {
  const PropellerOptions& o = m_options;
  const Real theta = incidence(velocity);
  const Real wake = o.wake_fraction * std::exp(-std::pow(o.wake_decay * theta, o.wake_exponent));
  return velocity(0) * (1 - wake) / (revolutions * o.diameter * (1 - o.wake_fraction));
}

Real Propeller::thrust_coefficient(Real j) const {
  return polynomial(m_options.thrust_coefficients, j);
}

Real Propeller::torque_coefficient(Real j) const {
  return polynomial(m_options.torque_coefficients, j);
}

Vec6 Propeller::load(const Vec6& velocity, Real commanded_speed) const {
  Vec6 f = Vec6::Zero();
  const Real n = revolutions(commanded_speed);
  if (n == 0)
    return f;
  const PropellerOptions& o = m_options;
  const Real j = std::clamp<Real>(advance_ratio(velocity, n), 0, o.max_advance_ratio);
  const Real d2 = o.diameter * o.diameter;
  const Real rho_n2_d4 = o.density * n * n * d2 * d2;
  f(0) = rho_n2_d4 * o.thrust_deduction_factor * thrust_coefficient(j);  // A.4
  f(3) = -rho_n2_d4 * o.diameter * torque_coefficient(j);                // A.5
  return f;
}

Real Propeller::self_propulsion_advance_ratio(const PropellerOptions& options, Real resistance,
                                              Real speed) {
  PropellerOptions o = options;
  o.self_propulsion_advance_ratio = 1;  // not used here; keeps validate() honest
  o.validate();
  require_input(std::isfinite(resistance) && resistance > 0 && std::isfinite(speed) && speed > 0,
                "propeller: self-propulsion needs a positive resistance [N] and speed [m/s], got " +
                    std::to_string(resistance) + " N and " + std::to_string(speed) + " m/s");
  // g(J) = K_T(J)/J² − R/(ρu²D²(1−t)) falls from +∞ at J → 0⁺ to < 0 where
  // K_T reaches zero: bracket on (0, J_max], then bisect.
  const Real target = resistance / (o.density * speed * speed * o.diameter * o.diameter *
                                    o.thrust_deduction_factor);
  const auto g = [&](Real j) { return polynomial(o.thrust_coefficients, j) / (j * j) - target; };
  Real hi = 0;
  constexpr Real j_max = 10;
  for (int i = 1; i <= 1000; ++i) {
    hi = j_max * i / 1000;
    if (g(hi) < 0)
      break;
  }
  Real lo = 1e-6;
  if (!(g(lo) > 0 && g(hi) < 0))
    throw NumericalError("propeller: no advance ratio in (0, 10] gives self-propulsion at " +
                         std::to_string(speed) + " m/s against " + std::to_string(resistance) +
                         " N (check K_T)");
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (g(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace oversea
