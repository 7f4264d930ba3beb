#include "bodies/SubmarineSubsystems.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodies/Attitude.hpp"
#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

/// InputError unless `schedule` has no tag at or after `from`, when a
/// closed-loop controller takes its channel.
void require_no_tags_after(const CommandSchedule& schedule, Real from, const std::string& body,
                           const std::string& channel, const std::string& controller) {
  if (!schedule.tags().empty() && schedule.tags().back().time >= from) {
    throw InputError("body '" + body + "': the " + channel + " schedule has a command at t = " +
                     std::to_string(schedule.tags().back().time) + " s, but the " + controller +
                     " drives the " + channel + " from t = " + std::to_string(from) +
                     " s; end the schedule before");
  }
}

Real wrapped(Real angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

void tell_ballast(BallastTanks& ballast, Real time, const BodyState& s) {
  const EulerAngles e = s.euler();
  ballast.update(time, s.position, s.inertial_velocity(), e.pitch,
                 euler_rates(e, s.velocity.tail<3>()).pitch);
}

}  // namespace

ActuatorOptions SubmarineSubsystemsOptions::prompt_actuator(Real lower_limit, Real upper_limit) {
  ActuatorOptions o;
  o.natural_frequency = 100;
  o.rate_limit = 1e6;
  o.lower_limit = lower_limit;
  o.upper_limit = upper_limit;
  return o;
}

SubmarineSubsystems::SubmarineSubsystems(const SubmarineSubsystemsOptions& options,
                                         const std::string& body, Real start_time,
                                         const BodyState& initial)
    : m_options(options),
      m_stern_planes(options.stern_plane_actuator, options.stern_planes, start_time),
      m_rudder(options.rudder_actuator, options.rudder, start_time),
      m_bow_planes(options.bow_plane_actuator, options.bow_planes, start_time),
      m_speed(options.speed_actuator, options.commanded_speed, start_time) {
  if (options.control_surfaces)
    m_controls.emplace(*options.control_surfaces);
  if (options.propeller)
    m_propeller.emplace(*options.propeller);
  if (options.ballast) {
    m_ballast = std::make_unique<BallastTanks>(*options.ballast);
    tell_ballast(*m_ballast, start_time, initial);
  } else {
    options.mass.validate(body);
  }
  if (options.autopilot) {
    m_autopilot.emplace(*options.autopilot);
    const Real delay = options.autopilot->reaction_delay;
    for (const AutopilotOrder& o : options.autopilot_orders) {
      switch (o.kind) {
        case AutopilotOrder::Kind::depth:
          m_autopilot->order_depth(o.time, o.value);
          m_autopilot_planes_from = std::min(m_autopilot_planes_from, o.time + delay);
          break;
        case AutopilotOrder::Kind::pitch:
          m_autopilot->order_pitch(o.time, o.value);
          m_autopilot_planes_from = std::min(m_autopilot_planes_from, o.time + delay);
          break;
        case AutopilotOrder::Kind::heading:
          m_autopilot->order_heading(o.time, o.value);
          m_autopilot_rudder_from = std::min(m_autopilot_rudder_from, o.time + delay);
          break;
        case AutopilotOrder::Kind::speed:
          m_speed_orders.push_back({o.time + delay, o.kind, o.value});
          break;
      }
    }
    std::stable_sort(
        m_speed_orders.begin(), m_speed_orders.end(),
        [](const AutopilotOrder& a, const AutopilotOrder& b) { return a.time < b.time; });
    if (!m_speed_orders.empty()) {
      require_no_tags_after(options.commanded_speed, m_speed_orders.front().time, body, "speed",
                            "autopilot");
    }
    require_no_tags_after(options.stern_planes, m_autopilot_planes_from, body, "stern-plane",
                          "autopilot");
    require_no_tags_after(options.rudder, m_autopilot_rudder_from, body, "rudder", "autopilot");
  } else {
    require_input(options.autopilot_orders.empty(),
                  "body '" + body + "': autopilot orders were given but no autopilot");
  }
  if (options.zig_zag) {
    m_zig_zag.emplace(*options.zig_zag);
    const bool vertical = options.zig_zag_plane == ZigZagPlane::vertical;
    const Real from = options.zig_zag->start_time;
    require_no_tags_after(vertical ? options.stern_planes : options.rudder, from, body,
                          vertical ? "stern-plane" : "rudder", "zig-zag");
    require_input(vertical ? from < m_autopilot_planes_from : from < m_autopilot_rudder_from,
                  "body '" + body + "': the zig-zag and the autopilot would drive the same plane");
  }
}

MassSchedule SubmarineSubsystems::mass_schedule() const {
  return m_ballast ? m_ballast->schedule() : constant_mass(m_options.mass);
}

void SubmarineSubsystems::steer(Real t, const BodyState& s) {
  const EulerAngles e = s.euler();
  const EulerAngles rates = euler_rates(e, s.velocity.tail<3>());
  if (m_autopilot) {
    const AutopilotMeasurement m{
        s.position.z(), s.inertial_velocity().z(), e.pitch, rates.pitch, e.yaw, rates.yaw};
    const AutopilotOutput out = m_autopilot->update(t, m);
    if (t >= m_autopilot_planes_from)
      m_stern_planes.command(t, out.stern_planes);
    if (t >= m_autopilot_rudder_from)
      m_rudder.command(t, out.rudder);
    // Speed orders take effect at the first step that starts after them.
    std::size_t due = 0;
    for (; due < m_speed_orders.size() && m_speed_orders[due].time <= t; ++due)
      m_speed.command(t, m_speed_orders[due].value);
    m_speed_orders.erase(m_speed_orders.begin(),
                         m_speed_orders.begin() + static_cast<std::ptrdiff_t>(due));
  }
  if (m_zig_zag && t >= m_zig_zag->options().start_time) {
    if (!m_zig_zag_started)
      m_zig_zag_heading0 = e.yaw;
    m_zig_zag_started = true;
    const bool vertical = m_options.zig_zag_plane == ZigZagPlane::vertical;
    const Real command =
        m_zig_zag->update(t, vertical ? e.pitch : wrapped(e.yaw - m_zig_zag_heading0));
    (vertical ? m_stern_planes : m_rudder).command(t, command);
  }
}

Vec6 SubmarineSubsystems::load(Real time, const BodyState& state) const {
  Vec6 f = propeller_load(time, state);
  if (m_controls)
    f += m_controls->load(state.velocity, deflections(time));
  return f;
}

void SubmarineSubsystems::after_step(Real time, const BodyState& state) {
  if (m_ballast)
    tell_ballast(*m_ballast, time, state);
}

ControlDeflections SubmarineSubsystems::deflections(Real time) const {
  return {m_stern_planes.value(time), m_rudder.value(time), m_bow_planes.value(time)};
}

Real SubmarineSubsystems::propeller_revolutions(Real time) const {
  return m_propeller ? m_propeller->revolutions(commanded_speed(time)) : 0.0;
}

Vec6 SubmarineSubsystems::propeller_load(Real time, const BodyState& state) const {
  return m_propeller ? m_propeller->load(state.velocity, commanded_speed(time)) : Vec6::Zero();
}

std::vector<Real> SubmarineSubsystems::zig_zag_switch_times() const {
  return m_zig_zag ? m_zig_zag->switch_times() : std::vector<Real>{};
}

void SubmarineSubsystems::write_checkpoint(BinaryWriter& out) const {
  out.tag("submarine-subsystems");
  for (const ActuatedCommand* c : {&m_stern_planes, &m_rudder, &m_bow_planes, &m_speed})
    c->write_checkpoint(out);
  out.value(static_cast<std::int8_t>(m_ballast != nullptr));
  if (m_ballast)
    m_ballast->write_checkpoint(out);
  out.value(static_cast<std::int8_t>(m_autopilot.has_value()));
  if (m_autopilot)
    m_autopilot->write_checkpoint(out);
  out.vector(m_speed_orders);
  out.value(static_cast<std::int8_t>(m_zig_zag.has_value()));
  if (m_zig_zag)
    m_zig_zag->write_checkpoint(out);
  out.value(static_cast<std::int8_t>(m_zig_zag_started));
  out.value(m_zig_zag_heading0);
}

void SubmarineSubsystems::read_checkpoint(BinaryReader& in) {
  in.expect_tag("submarine-subsystems");
  for (ActuatedCommand* c : {&m_stern_planes, &m_rudder, &m_bow_planes, &m_speed})
    c->read_checkpoint(in);
  auto same = [&](bool written, bool here, const char* what) {
    if (written != here) {
      throw InputError(std::string("the checkpoint's subsystems ") + (written ? "have" : "lack") +
                       " " + what + "; this case's " + (here ? "have" : "lack") +
                       " it (another case?)");
    }
  };
  const bool ballast = in.value<std::int8_t>() != 0;
  same(ballast, m_ballast != nullptr, "ballast tanks");
  if (m_ballast)
    m_ballast->read_checkpoint(in);
  const bool autopilot = in.value<std::int8_t>() != 0;
  same(autopilot, m_autopilot.has_value(), "an autopilot");
  if (m_autopilot)
    m_autopilot->read_checkpoint(in);
  m_speed_orders = in.vector<AutopilotOrder>();
  const bool zig_zag = in.value<std::int8_t>() != 0;
  same(zig_zag, m_zig_zag.has_value(), "a zig-zag");
  if (m_zig_zag)
    m_zig_zag->read_checkpoint(in);
  m_zig_zag_started = in.value<std::int8_t>() != 0;
  m_zig_zag_heading0 = in.value<Real>();
}

}  // namespace oversea
