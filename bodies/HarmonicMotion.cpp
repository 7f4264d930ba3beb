#include "bodies/HarmonicMotion.hpp"

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace oversea {

HarmonicMotion::HarmonicMotion(const HarmonicMotionSpec& spec) : m_spec(spec) {
  require_input(std::isfinite(spec.frequency) && spec.frequency > 0,
                "harmonic motion: frequency must be > 0 Hz, got " + std::to_string(spec.frequency));
  require_input(spec.mean.position.allFinite() && spec.mean.attitude.coeffs().allFinite() &&
                    spec.mean.attitude.norm() > 0 && spec.amplitude.allFinite() &&
                    std::isfinite(spec.phase) && spec.rotation_axis.allFinite() &&
                    std::isfinite(spec.rotation_amplitude) && std::isfinite(spec.rotation_phase) &&
                    std::isfinite(spec.start_time),
                "harmonic motion: mean pose, amplitudes, phases and start time must be finite");
  require_input(spec.rotation_amplitude == 0 || spec.rotation_axis.norm() > 0,
                "harmonic motion: a rotation amplitude needs a non-zero rotation axis");
  m_spec.mean.attitude.normalize();
  if (m_spec.rotation_axis.norm() > 0)
    m_spec.rotation_axis.normalize();
}

BodyState HarmonicMotion::state_at(Real time) const {
  const HarmonicMotionSpec& s = m_spec;
  const Real omega = 2 * std::numbers::pi * s.frequency;
  const Real t = time - s.start_time;
  // Translation (inertial): x, ẋ, ẍ.
  const Real arg = omega * t + s.phase;
  const Vec3 x = s.mean.position + s.amplitude * std::sin(arg);
  const Vec3 v_inertial = s.amplitude * (omega * std::cos(arg));
  const Vec3 a_inertial = s.amplitude * (-omega * omega * std::sin(arg));
  // Rotation about a fixed body axis: angle, rate, angular acceleration.
  const Real arg_r = omega * t + s.rotation_phase;
  const Real angle = s.rotation_amplitude * std::sin(arg_r);
  const Real rate = s.rotation_amplitude * omega * std::cos(arg_r);
  const Real rate_dot = -s.rotation_amplitude * omega * omega * std::sin(arg_r);

  BodyState out;
  out.position = x;
  out.attitude = (s.mean.attitude * Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.rotation_axis)))
                     .normalized();
  const Mat3 to_body = out.attitude.conjugate().toRotationMatrix();
  const Vec3 w = s.rotation_axis * rate;  // body axes: the axis is fixed in the body
  const Vec3 v = to_body * v_inertial;
  // d/dt (Rᵀ ẋ) = Rᵀ ẍ − ω × (Rᵀ ẋ).
  out.velocity << v, w;
  out.acceleration << to_body * a_inertial - w.cross(v), s.rotation_axis * rate_dot;
  return out;
}

}  // namespace oversea
