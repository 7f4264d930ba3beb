#include "bodies/SpeedRampMotion.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace oversea {

SpeedRampMotion::SpeedRampMotion(const SpeedRampOptions& options) : m_options(options) {
  const bool by_time = !std::isnan(options.duration);
  const bool by_distance = !std::isnan(options.distance);
  require_input(by_time != by_distance,
                "speed ramp: give exactly one of duration [s] and distance [m]");
  require_input(std::isfinite(options.initial_speed) && std::isfinite(options.final_speed) &&
                    std::isfinite(options.start_time) && options.start_position.allFinite() &&
                    options.attitude.coeffs().allFinite() && options.attitude.norm() > 0,
                "speed ramp: speeds, start time, position and attitude must be finite");
  if (by_time) {
    require_input(
        std::isfinite(options.duration) && options.duration > 0,
        "speed ramp: duration must be positive [s], got " + std::to_string(options.duration));
    m_duration = options.duration;
  } else {
    require_input(
        std::isfinite(options.distance) && options.distance > 0,
        "speed ramp: distance must be positive [m], got " + std::to_string(options.distance));
    const Real mean2 = options.initial_speed + options.final_speed;
    require_input(mean2 > 0, "speed ramp over a distance needs initial + final speed > 0");
    m_duration = 2 * options.distance / mean2;
  }
  m_options.attitude.normalize();
}

BodyState SpeedRampMotion::state_at(Real time) const {
  const Real u0 = m_options.initial_speed, u1 = m_options.final_speed;
  const Real a = (u1 - u0) / m_duration;
  const Real tau = time - m_options.start_time;
  Real distance, speed, accel = 0;
  if (tau <= 0) {
    distance = u0 * tau;
    speed = u0;
  } else if (tau < m_duration) {
    distance = u0 * tau + 0.5 * a * tau * tau;
    speed = u0 + a * tau;
    accel = a;
  } else {
    distance = 0.5 * (u0 + u1) * m_duration + u1 * (tau - m_duration);
    speed = u1;
  }
  BodyState s;
  s.attitude = m_options.attitude;
  s.position = m_options.start_position + distance * (m_options.attitude * Vec3::UnitX());
  s.velocity(0) = speed;
  s.acceleration(0) = accel;
  return s;
}

}  // namespace oversea
