#include "bodies/FastManoeuvre.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "bodies/FlowAngles.hpp"
#include "bodies/RigidBodyEquations.hpp"
#include "bodies/RollStability.hpp"
#include "core/Error.hpp"

namespace oversea {

FastManoeuvre::FastManoeuvre(const FastManoeuvreOptions& options, Real start_time,
                             const BodyState& initial)
    : m_options(options),
      m_hydrodynamics(options.hydrodynamics),
      m_subsystems(std::make_unique<SubmarineSubsystems>(options.subsystems, options.name,
                                                         start_time, initial)),
      m_body(options.name, m_subsystems->mass_schedule(), options.dof_mask, options.integrator) {
  require_input(std::isfinite(options.jacobian_scale) && options.jacobian_scale > 0,
                "fast manoeuvre: jacobian_scale must be positive, got " +
                    std::to_string(options.jacobian_scale));
  m_body.initialise(start_time, initial);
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

Vec6 FastManoeuvre::load(Real time, const BodyState& state) const {
  return m_hydrodynamics.load(state) + m_subsystems->load(time, state);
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
  const BallastTanks* ballast = m_subsystems->ballast();
  const MassProperties p = ballast ? ballast->mass_properties(time, s.position.z(), s.euler().pitch)
                                   : m_options.subsystems.mass;
  const Mat6 mass_matrix = rigid_body_mass_matrix(p) + m_hydrodynamics.added_mass();
  // Everything but the added-mass term, which the mass matrix now carries.
  const Vec6 external = m_hydrodynamics.velocity_load(s.velocity) + m_subsystems->load(time, s);
  Vec13 rate;
  rate.head<6>() =
      rigid_body_acceleration(mass_matrix, p, s.velocity, s.attitude, external, m_options.dof_mask);
  rate.segment<3>(6) = position_rate(s.attitude, s.velocity);
  rate.tail<4>() = quaternion_rate(s.attitude, s.velocity.tail<3>());
  return rate;
}

}  // namespace oversea
