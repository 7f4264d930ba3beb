#include "bodies/ConstantVelocityMotion.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace oversea {

ConstantVelocityMotion::ConstantVelocityMotion(Real start_time, const BodyState& start)
    : m_start_time(start_time), m_start(start) {
  require_input(std::isfinite(start_time) && start.position.allFinite() &&
                    start.velocity.allFinite() && start.attitude.coeffs().allFinite() &&
                    start.attitude.norm() > 0,
                "constant-velocity motion: start time and state must be finite");
  m_start.attitude.normalize();
  m_start.acceleration.setZero();
}

BodyState ConstantVelocityMotion::state_at(Real time) const {
  const Real t = time - m_start_time;
  const Vec3 v = m_start.velocity.head<3>();
  const Vec3 w = m_start.velocity.tail<3>();
  const Real a = w.norm();
  Mat3 s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  // ∫₀ᵗ exp(S τ) dτ = t I + c1 S + c2 S², S = [ω]×, from Rodrigues' formula;
  // series for small |ω|t, where the closed forms cancel.
  const Real at = a * t;
  Real c1, c2;
  if (std::abs(at) < 1e-4) {
    c1 = t * t / 2 - a * a * t * t * t * t / 24;
    c2 = t * t * t / 6 - a * a * t * t * t * t * t / 120;
  } else {
    c1 = (1 - std::cos(at)) / (a * a);
    c2 = (t - std::sin(at) / a) / (a * a);
  }
  BodyState out = m_start;
  out.position =
      m_start.position + m_start.attitude * ((t * Mat3::Identity() + c1 * s + c2 * s * s) * v);
  out.attitude = (m_start.attitude *
                  Eigen::Quaterniond(Eigen::AngleAxisd(at, a > 0 ? Vec3(w / a) : Vec3::UnitX())))
                     .normalized();
  return out;
}

}  // namespace oversea
