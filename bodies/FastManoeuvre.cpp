#include "bodies/FastManoeuvre.hpp"

#include <cmath>

#include "bodies/RigidBodyEquations.hpp"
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
