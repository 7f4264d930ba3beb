#include "bodies/Autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

void require_gains(const PidGains& g, const char* loop) {
  require_input(
      std::isfinite(g.proportional) && std::isfinite(g.integral) && std::isfinite(g.derivative),
      std::string("autopilot: ") + loop + " gains must be finite");
}

void require_limit(Real value, const char* name) {
  require_input(
      std::isfinite(value) && value > 0,
      std::string("autopilot: ") + name + " must be positive [rad], got " + std::to_string(value));
}

void require_sign(Real value, const char* name) {
  require_input(value == 1 || value == -1, std::string("autopilot: ") + name +
                                               " must be +1 or -1, got " + std::to_string(value));
}

// Heading difference in (−π, π].
Real wrap(Real angle) {
  const Real two_pi = 2 * std::numbers::pi;
  Real a = std::fmod(angle + std::numbers::pi, two_pi);
  if (a <= 0)
    a += two_pi;
  return a - std::numbers::pi;
}

}  // namespace

void AutopilotOptions::validate() const {
  require_gains(depth, "depth");
  require_gains(pitch, "pitch");
  require_gains(heading, "heading");
  require_limit(max_pitch_command, "max_pitch_command");
  require_limit(stern_plane_limit, "stern_plane_limit");
  require_limit(rudder_limit, "rudder_limit");
  require_sign(stern_plane_sign, "stern_plane_sign");
  require_sign(rudder_sign, "rudder_sign");
  require_input(
      std::isfinite(reaction_delay) && reaction_delay >= 0,
      "autopilot: reaction_delay must be >= 0 [s], got " + std::to_string(reaction_delay));
}

Autopilot::Autopilot(const AutopilotOptions& options) : m_options(options) {
  m_options.validate();
}

void Autopilot::order(Real time, Kind kind, Real value) {
  require_input(std::isfinite(time) && std::isfinite(value),
                "autopilot: order time and value must be finite");
  const Order o{time + m_options.reaction_delay, kind, value};
  // Stable insertion: orders with the same effective time apply in the order given.
  const auto it =
      std::upper_bound(m_orders.begin(), m_orders.end(), o.effective_time,
                       [](Real t, const Order& other) { return t < other.effective_time; });
  m_orders.insert(it, o);
}

void Autopilot::order_depth(Real time, Real depth) {
  order(time, Kind::depth, depth);
}

void Autopilot::order_pitch(Real time, Real pitch) {
  order(time, Kind::pitch, pitch);
}

void Autopilot::order_heading(Real time, Real heading) {
  order(time, Kind::heading, heading);
}

Real Autopilot::pid(Loop& loop, const PidGains& g, Real error, Real rate_of_error, Real dt,
                    Real limit) {
  const Real trial_integral = loop.integral + error * dt;
  const Real trial =
      g.proportional * error + g.integral * trial_integral + g.derivative * rate_of_error;
  // Conditional integration: do not wind up while saturated and the error
  // pushes further into the limit.
  const bool saturated = std::abs(trial) > limit && error * g.integral * trial > 0;
  if (!saturated)
    loop.integral = trial_integral;
  const Real out =
      g.proportional * error + g.integral * loop.integral + g.derivative * rate_of_error;
  return std::clamp(out, -limit, limit);
}

AutopilotOutput Autopilot::update(Real time, const AutopilotMeasurement& m) {
  require_input(std::isfinite(time), "autopilot: update time must be finite");
  if (m_started && !(time >= m_last_time)) {
    throw InputError("autopilot: update at t = " + std::to_string(time) +
                     " s is before the previous one at t = " + std::to_string(m_last_time) + " s");
  }
  const Real dt = m_started ? time - m_last_time : 0;
  m_started = true;
  m_last_time = time;
  std::size_t applied = 0;
  for (; applied < m_orders.size() && m_orders[applied].effective_time <= time; ++applied) {
    const Order& o = m_orders[applied];
    Loop& loop = o.kind == Kind::depth ? m_depth : o.kind == Kind::pitch ? m_pitch : m_heading;
    if (!loop.active)
      loop.integral = 0;
    loop.active = true;
    loop.set_point = o.value;
    if (o.kind == Kind::pitch)
      m_depth.active = false;  // a pitch order overrides depth keeping
    if (o.kind == Kind::depth)
      m_pitch.active = true;  // depth keeping drives the pitch loop
  }
  m_orders.erase(m_orders.begin(), m_orders.begin() + static_cast<std::ptrdiff_t>(applied));

  const AutopilotOptions& o = m_options;
  AutopilotOutput out;
  if (m_depth.active) {
    // Deeper (positive error) needs the bow down (negative pitch).
    const Real error = m_depth.set_point - m.depth;
    m_pitch.set_point = -pid(m_depth, o.depth, error, -m.depth_rate, dt, o.max_pitch_command);
  }
  if (m_pitch.active) {
    out.pitch_command = m_pitch.set_point;
    const Real demand =
        pid(m_pitch, o.pitch, m_pitch.set_point - m.pitch, -m.pitch_rate, dt, o.stern_plane_limit);
    out.stern_planes = o.stern_plane_sign * demand;
  }
  if (m_heading.active) {
    const Real demand = pid(m_heading, o.heading, wrap(m_heading.set_point - m.heading),
                            -m.heading_rate, dt, o.rudder_limit);
    out.rudder = o.rudder_sign * demand;
  }
  return out;
}

void Autopilot::write_checkpoint(BinaryWriter& out) const {
  out.tag("autopilot");
  out.vector(m_orders);
  for (const Loop* l : {&m_depth, &m_pitch, &m_heading})
    out.value(*l);
  out.value(static_cast<std::int8_t>(m_started));
  out.value(m_last_time);
}

void Autopilot::read_checkpoint(BinaryReader& in) {
  in.expect_tag("autopilot");
  m_orders = in.vector<Order>();
  for (Loop* l : {&m_depth, &m_pitch, &m_heading})
    *l = in.value<Loop>();
  m_started = in.value<std::int8_t>() != 0;
  m_last_time = in.value<Real>();
}

}  // namespace oversea
