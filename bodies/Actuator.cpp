#include "bodies/Actuator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

// Response of x'' + 2ζx' + x = 0 in normalised time τ = ω t from x(0) = x0,
// x'(0) = v0 (per unit τ): x = e^{−ζτ}(x0 cos(ωd τ) + (v0 + ζ x0)/ωd sin(ωd τ)),
// x' = e^{−ζτ}(v0 cos(ωd τ) − (x0 + ζ v0)/ωd sin(ωd τ)), ωd = √(1 − ζ²).
struct Normalised {
  Real zeta, wd;
  Real x(Real x0, Real v0, Real tau) const {
    return std::exp(-zeta * tau) *
           (x0 * std::cos(wd * tau) + (v0 + zeta * x0) / wd * std::sin(wd * tau));
  }
  Real dx(Real x0, Real v0, Real tau) const {
    return std::exp(-zeta * tau) *
           (v0 * std::cos(wd * tau) - (x0 + zeta * v0) / wd * std::sin(wd * tau));
  }
};

}  // namespace

void ActuatorOptions::validate() const {
  require_input(std::isfinite(natural_frequency) && natural_frequency > 0,
                "actuator: natural_frequency must be positive [rad/s], got " +
                    std::to_string(natural_frequency));
  require_input(std::isfinite(damping_ratio) && damping_ratio > 0 && damping_ratio < 1,
                "actuator: damping_ratio must be in (0, 1), got " + std::to_string(damping_ratio));
  require_input(std::isfinite(rate_limit) && rate_limit > 0,
                "actuator: rate_limit must be positive, got " + std::to_string(rate_limit));
  require_input(
      std::isfinite(lower_limit) && std::isfinite(upper_limit) && lower_limit < upper_limit,
      "actuator: lower_limit " + std::to_string(lower_limit) + " must be below upper_limit " +
          std::to_string(upper_limit));
}

Actuator::Actuator(const ActuatorOptions& options, Real initial_value, Real time)
    : m_options(options) {
  m_options.validate();
  require_input(std::isfinite(initial_value) && std::isfinite(time),
                "actuator: initial value and time must be finite");
  m_time = time;
  m_start = m_target = std::clamp(initial_value, m_options.lower_limit, m_options.upper_limit);
  m_frequency = m_options.natural_frequency;
}

Real Actuator::peak_rate(Real initial_value, Real initial_rate, Real target, Real frequency,
                         Real damping_ratio) {
  const Normalised n{damping_ratio, std::sqrt(1 - damping_ratio * damping_ratio)};
  const Real x0 = initial_value - target;
  const Real v0 = initial_rate / frequency;
  // x' is itself a damped oscillation; its extrema are where x'' = 0, spaced
  // by π/ωd with magnitudes falling by e^{−ζπ/ωd}: only the first counts.
  // x'' = e^{−ζτ}(a cos + b sin) with a = x''(0), b = (x'''(0) + ζ a)/ωd.
  const Real a = -x0 - 2 * n.zeta * v0;
  const Real b = ((-v0 - 2 * n.zeta * a) + n.zeta * a) / n.wd;
  // a cos(ωd τ) + b sin(ωd τ) = 0 → ωd τ = atan2(a, −b) taken in (0, π].
  Real phase = std::atan2(a, -b);
  if (phase <= 0)
    phase += std::numbers::pi;
  const Real first = std::abs(n.dx(x0, v0, phase / n.wd));
  return frequency * std::max(std::abs(v0), first);
}

void Actuator::command(Real time, Real target) {
  require_input(std::isfinite(time) && std::isfinite(target),
                "actuator: command time and value must be finite");
  if (!(time >= m_time)) {
    throw InputError("actuator: command at t = " + std::to_string(time) +
                     " s is before the last one at t = " + std::to_string(m_time) + " s");
  }
  const Real clipped = std::clamp(target, m_options.lower_limit, m_options.upper_limit);
  if (clipped == m_target)
    return;
  const Real start = value(time);
  // The rate is zero while held at a stop (value() clipped): start from there.
  const Real start_rate = start == unclipped(time) ? unclipped_rate(time) : 0;
  m_time = time;
  m_start = start;
  m_start_rate = start_rate;
  m_target = clipped;
  const Real zeta = m_options.damping_ratio;
  const Real limit = m_options.rate_limit;
  Real w = m_options.natural_frequency;
  if (peak_rate(start, start_rate, clipped, w, zeta) > limit) {
    // Peak rate → |δ̇0| ≤ limit as ω → 0 and exceeds the limit at ω_max:
    // bisect, keeping the low side (never above the limit). If a command
    // arrives exactly at a rate peak (|δ̇0| = limit) no ω > 0 keeps below it;
    // the floor ω_max/100 then lets the rate exceed the limit by a hair
    // rather than ramp forever.
    const Real floor = 1e-2 * w;
    Real lo = floor, hi = w;
    for (int i = 0; i < 100; ++i) {
      const Real mid = 0.5 * (lo + hi);
      (peak_rate(start, start_rate, clipped, mid, zeta) > limit ? hi : lo) = mid;
    }
    w = lo;
  }
  m_frequency = w;
}

Real Actuator::unclipped(Real time) const {
  const Real zeta = m_options.damping_ratio;
  const Normalised n{zeta, std::sqrt(1 - zeta * zeta)};
  const Real tau = m_frequency * (time - m_time);
  return m_target + n.x(m_start - m_target, m_start_rate / m_frequency, tau);
}

Real Actuator::unclipped_rate(Real time) const {
  const Real zeta = m_options.damping_ratio;
  const Normalised n{zeta, std::sqrt(1 - zeta * zeta)};
  const Real tau = m_frequency * (time - m_time);
  return m_frequency * n.dx(m_start - m_target, m_start_rate / m_frequency, tau);
}

Real Actuator::value(Real time) const {
  return std::clamp(unclipped(time), m_options.lower_limit, m_options.upper_limit);
}

Real Actuator::rate(Real time) const {
  const Real v = unclipped(time);
  return v == value(time) ? unclipped_rate(time) : 0;
}

void Actuator::write_checkpoint(BinaryWriter& out) const {
  for (Real v : {m_time, m_start, m_start_rate, m_target, m_frequency})
    out.value(v);
}

void Actuator::read_checkpoint(BinaryReader& in) {
  for (Real* v : {&m_time, &m_start, &m_start_rate, &m_target, &m_frequency})
    *v = in.value<Real>();
}

}  // namespace oversea
