#pragma once
// Small bodies and loads shared by the integrator tests.

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bodies/Bdf2PredictorCorrector.hpp"

namespace oversea::test {

/// Neutrally buoyant body, CG and CB at the origin, diagonal inertia.
inline MassProperties neutral_body(Real mass, const Vec3& inertia) {
  MassProperties p;
  p.mass = mass;
  p.inertia = inertia.asDiagonal();
  p.volume = mass / p.density;
  return p;
}

/// Options converging to round-off, for accuracy tests.
inline IntegratorOptions tight_options(const std::string& corrector) {
  IntegratorOptions o;
  o.corrector = corrector;
  o.max_correctors = 200;
  o.position_tolerance = 1e-13;
  o.angle_tolerance = 1e-13;
  o.velocity_tolerance = 1e-13;
  o.angular_rate_tolerance = 1e-13;
  o.require_convergence = true;
  return o;
}

/// Heave oscillator: F_H = −m_a ẇ − c w − k z0 (added mass, damping, spring).
struct HeaveOscillator {
  Real mass = 1, added_mass = 1.13, damping = 0.3, stiffness = 4;
  Real z0 = 0.1;

  LoadFunction load() const {
    return [*this](Real, const BodyState& s) {
      Vec6 f = Vec6::Zero();
      f(2) = -added_mass * s.acceleration(2) - damping * s.velocity(2) - stiffness * s.position.z();
      return f;
    };
  }
  HydrodynamicDerivatives derivatives() const {
    HydrodynamicDerivatives d;
    d.added_mass(2, 2) = added_mass;
    d.damping(2, 2) = -damping;
    return d;
  }
  MassProperties properties() const { return neutral_body(mass, Vec3(1, 1, 1)); }
  BodyState initial() const {
    BodyState s;
    s.position.z() = z0;
    return s;
  }
  /// Exact z0(t) and w(t) of (m + m_a) z̈ + c ż + k z = 0, z(0) = z0, ż(0) = 0.
  std::pair<Real, Real> exact(Real t) const {
    const Real mt = mass + added_mass;
    const Real w0 = std::sqrt(stiffness / mt);
    const Real zeta = damping / (2 * std::sqrt(stiffness * mt));
    const Real wd = w0 * std::sqrt(1 - zeta * zeta);
    const Real sigma = zeta * w0;
    const Real a = z0, b = sigma * z0 / wd;
    const Real e = std::exp(-sigma * t);
    const Real z = e * (a * std::cos(wd * t) + b * std::sin(wd * t));
    const Real dz =
        e * ((-sigma * a + wd * b) * std::cos(wd * t) + (-sigma * b - wd * a) * std::sin(wd * t));
    return {z, dz};
  }
};

/// Observed orders log2(e_k / e_{k+1}) of an error sequence for halved steps.
inline std::vector<Real> observed_orders(const std::vector<Real>& errors) {
  std::vector<Real> p;
  for (std::size_t i = 0; i + 1 < errors.size(); ++i)
    p.push_back(std::log2(errors[i] / errors[i + 1]));
  return p;
}

}  // namespace oversea::test
