#include "bodies/FastManoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodies/FlowAngles.hpp"
#include "bodies/RigidBodyEquations.hpp"
#include "bodies/RollStability.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

std::unique_ptr<BallastTanks> make_ballast(const BallastTanksOptions& options, Real time,
                                           const BodyState& initial) {
  auto ballast = std::make_unique<BallastTanks>(options);
  const EulerAngles e = initial.euler();
  ballast->update(time, initial.position, initial.inertial_velocity(), e.pitch,
                  euler_rates(e, initial.velocity.tail<3>()).pitch);
  return ballast;
}

/// InputError unless `schedule` has no tag at or after `from`, when a
/// closed-loop controller takes its channel.
void require_no_tags_after(const CommandSchedule& schedule, Real from, const std::string& channel,
                           const std::string& controller) {
  if (!schedule.tags().empty() && schedule.tags().back().time >= from) {
    throw InputError("fast manoeuvre: the " + channel + " schedule has a command at t = " +
                     std::to_string(schedule.tags().back().time) + " s, but the " + controller +
                     " drives the " + channel + " from t = " + std::to_string(from) +
                     " s; end the schedule before");
  }
}

Real wrapped(Real angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

}  // namespace

FastManoeuvre::FastManoeuvre(const FastManoeuvreOptions& options, Real start_time,
                             const BodyState& initial)
    : m_options(options),
      m_hydrodynamics(options.hydrodynamics),
      m_controls(options.control_surfaces),
      m_propeller(options.propeller),
      m_stern_planes(options.stern_plane_actuator, options.stern_planes, start_time),
      m_rudder(options.rudder_actuator, options.rudder, start_time),
      m_bow_planes(options.bow_plane_actuator, options.bow_planes, start_time),
      m_speed(options.speed_actuator, options.commanded_speed, start_time),
      m_ballast(make_ballast(options.ballast, start_time, initial)),
      m_body(options.name, m_ballast->schedule(), options.dof_mask, options.integrator) {
  require_input(std::isfinite(options.jacobian_scale) && options.jacobian_scale > 0,
                "fast manoeuvre: jacobian_scale must be positive, got " +
                    std::to_string(options.jacobian_scale));
  m_body.initialise(start_time, initial);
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
      }
    }
    require_no_tags_after(options.stern_planes, m_autopilot_planes_from, "stern-plane",
                          "autopilot");
    require_no_tags_after(options.rudder, m_autopilot_rudder_from, "rudder", "autopilot");
  } else {
    require_input(options.autopilot_orders.empty(),
                  "fast manoeuvre: autopilot orders were given but no autopilot");
  }
  if (options.zig_zag) {
    m_zig_zag.emplace(*options.zig_zag);
    const bool vertical = options.zig_zag_plane == ZigZagPlane::vertical;
    const Real from = options.zig_zag->start_time;
    require_no_tags_after(vertical ? options.stern_planes : options.rudder, from,
                          vertical ? "stern-plane" : "rudder", "zig-zag");
    require_input(vertical ? from < m_autopilot_planes_from : from < m_autopilot_rudder_from,
                  "fast manoeuvre: the zig-zag and the autopilot would drive the same plane");
  }
}

void FastManoeuvre::steer() {
  const Real t = time();
  const BodyState& s = state();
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

Real FastManoeuvre::propeller_revolutions(Real time) const {
  return m_propeller.revolutions(commanded_speed(time));
}

Vec6 FastManoeuvre::propeller_load(Real time, const BodyState& state) const {
  return m_propeller.load(state.velocity, commanded_speed(time));
}

RollStabilityReport FastManoeuvre::roll_stability() const {
  const BodyState& s = state();
  const MassProperties& p = m_body.integrator().mass_properties();
  const Real rho = m_options.hydrodynamics.density, length = m_options.hydrodynamics.length;
  const Real speed = s.velocity.head<3>().norm();
  const Real buoyancy = p.density * p.gravity * p.volume, weight = p.mass * p.gravity;
  const Real bg = p.centre_of_gravity.z() - p.centre_of_buoyancy.z();
  const Real pitch = s.euler().pitch;
  RollStabilityReport r;
  r.dK_dPhi = m_hydrodynamics.roll_orientation_derivative(flow_angles(s.velocity).incidence);
  r.margin = roll_stability_margin(buoyancy, bg, pitch, rho, length, speed, r.dK_dPhi);
  r.index = roll_stability_index(buoyancy, bg, pitch, rho, length, speed, r.dK_dPhi);
  r.propeller_torque = propeller_load(time(), s)(3);
  // 5.5 with the CB off the centre line too: the lateral static moment is
  // y_G W − y_B B, passed as an effective y_G.
  const Real lateral =
      (p.centre_of_gravity.y() * weight - p.centre_of_buoyancy.y() * buoyancy) / weight;
  r.equilibrium_roll =
      equilibrium_roll(r.propeller_torque, lateral, weight,
                       0.5 * rho * length * length * length * speed * speed * r.dK_dPhi,
                       p.centre_of_buoyancy.z() - p.centre_of_gravity.z(), buoyancy);
  // 5.5 is a small-angle formula that diverges at the stability limit.
  if (std::abs(r.equilibrium_roll) > std::numbers::pi / 2)
    r.equilibrium_roll = std::numeric_limits<Real>::quiet_NaN();
  return r;
}

std::vector<Real> FastManoeuvre::zig_zag_switch_times() const {
  return m_zig_zag ? m_zig_zag->switch_times() : std::vector<Real>{};
}

ControlDeflections FastManoeuvre::deflections(Real time) const {
  return {m_stern_planes.value(time), m_rudder.value(time), m_bow_planes.value(time)};
}

Vec6 FastManoeuvre::load(Real time, const BodyState& state) const {
  return m_hydrodynamics.load(state) + m_controls.load(state.velocity, deflections(time)) +
         m_propeller.load(state.velocity, commanded_speed(time));
}

void FastManoeuvre::after_step() {
  const BodyState& s = m_body.state();
  const EulerAngles e = s.euler();
  m_ballast->update(m_body.time(), s.position, s.inertial_velocity(), e.pitch,
                    euler_rates(e, s.velocity.tail<3>()).pitch);
}

CorrectorReport FastManoeuvre::step(Real dt) {
  steer();
  m_body.integrator().set_load_derivatives(
      m_hydrodynamics.derivatives(state().velocity).scaled(m_options.jacobian_scale));
  const CorrectorReport r =
      m_body.advance(dt, [this](Real t, const BodyState& s) { return load(t, s); });
  after_step();
  return r;
}

Vec13 FastManoeuvre::state_rate(Real time, const Vec13& y) const {
  const BodyState s = unpack_state(y, Vec6::Zero());
  const MassProperties p = m_ballast->mass_properties(time, s.position.z(), s.euler().pitch);
  const Mat6 mass_matrix = rigid_body_mass_matrix(p) + m_hydrodynamics.added_mass();
  // Everything but the added-mass term, which the mass matrix now carries.
  const Vec6 external = m_hydrodynamics.velocity_load(s.velocity) +
                        m_controls.load(s.velocity, deflections(time)) +
                        m_propeller.load(s.velocity, commanded_speed(time));
  Vec13 rate;
  rate.head<6>() =
      rigid_body_acceleration(mass_matrix, p, s.velocity, s.attitude, external, m_options.dof_mask);
  rate.segment<3>(6) = position_rate(s.attitude, s.velocity);
  rate.tail<4>() = quaternion_rate(s.attitude, s.velocity.tail<3>());
  return rate;
}

}  // namespace oversea
