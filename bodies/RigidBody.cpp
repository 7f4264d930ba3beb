#include "bodies/RigidBody.hpp"

#include <stdexcept>

#include "core/Error.hpp"

namespace oversea {

RigidBody::RigidBody(std::string name, MassSchedule mass, const DofMask& mask,
                     const IntegratorOptions& options, MotionSchedule schedule)
    : m_name(name),
      m_integrator(std::move(name), std::move(mass), mask, options),
      m_schedule(std::move(schedule)) {}

void RigidBody::initialise(Real time, const BodyState& state) {
  m_mode = m_schedule.mode(time);
  m_prescribed_pending = false;
  m_integrator.initialise(
      time, m_mode == MotionMode::prescribed ? m_schedule.motion()->state_at(time) : state);
}

void RigidBody::initialise(Real time) {
  require_input(m_schedule.mode(time) == MotionMode::prescribed,
                "body '" + m_name + "': no initial state given and no prescribed motion at t = " +
                    std::to_string(time) + " s");
  initialise(time, BodyState{});
}

const BodyState& RigidBody::predict(Real dt) {
  if (m_prescribed_pending || m_integrator.step_pending())
    throw std::logic_error("body '" + m_name + "': predict() while a step is pending");
  if (!(dt > 0))
    throw InputError("body '" + m_name + "': time step must be positive [s], got " +
                     std::to_string(dt));
  const Real t_new = m_integrator.time() + dt;
  const MotionMode previous = m_mode;
  m_mode = m_schedule.mode(t_new);
  if (m_mode == MotionMode::free) {
    // Released: the loads (and so the acceleration) jump; restart with BDF1.
    if (previous == MotionMode::prescribed)
      m_integrator.restart_history();
    return m_integrator.predict(dt);
  }
  m_prescribed_time = t_new;
  m_prescribed_state = m_schedule.motion()->state_at(t_new);
  m_prescribed_pending = true;
  return m_prescribed_state;
}

CorrectorReport RigidBody::correct(const Vec6& hydrodynamic_load) {
  if (m_mode == MotionMode::free)
    return m_integrator.correct(hydrodynamic_load);
  if (!m_prescribed_pending)
    throw std::logic_error("body '" + m_name + "': correct() without a pending step");
  CorrectorReport r;
  r.iteration = 1;
  r.converged = true;
  return r;
}

bool RigidBody::wants_more_correctors(const CorrectorReport& last) const {
  return m_mode == MotionMode::free && m_integrator.wants_more_correctors(last);
}

void RigidBody::accept_step() {
  if (m_mode == MotionMode::free) {
    m_integrator.accept_step();
    return;
  }
  if (!m_prescribed_pending)
    throw std::logic_error("body '" + m_name + "': accept_step() without a pending step");
  m_integrator.impose_step(m_prescribed_time, m_prescribed_state);
  m_prescribed_pending = false;
}

CorrectorReport RigidBody::advance(Real dt, const LoadFunction& load) {
  predict(dt);
  CorrectorReport r;
  if (m_mode == MotionMode::prescribed) {
    r = correct(Vec6::Zero());  // the motion does not depend on loads
  } else {
    do {
      r = correct(load(time(), state()));
    } while (wants_more_correctors(r));
  }
  if (!r.converged && m_integrator.options().require_convergence)
    throw NumericalError("body '" + m_name + "': corrector did not converge in " +
                         std::to_string(r.iteration) +
                         " iterations at t = " + std::to_string(time()) + " s");
  accept_step();
  return r;
}

const BodyState& RigidBody::state() const {
  return m_prescribed_pending ? m_prescribed_state : m_integrator.state();
}

void RigidBody::write_checkpoint(BinaryWriter& out) const {
  if (m_prescribed_pending)
    throw std::logic_error("body '" + m_name + "': write_checkpoint() while a step is pending");
  out.tag("rigid-body-v1");
  out.value(static_cast<std::int8_t>(m_mode));
  m_integrator.write_checkpoint(out);
}

void RigidBody::read_checkpoint(BinaryReader& in) {
  in.expect_tag("rigid-body-v1");
  const auto mode = in.value<std::int8_t>();
  m_mode = static_cast<MotionMode>(mode);
  require_input(m_mode == MotionMode::free || m_mode == MotionMode::prescribed,
                "body '" + m_name + "': the checkpoint holds an unknown motion mode (" +
                    std::to_string(mode) + ")");
  m_prescribed_pending = false;
  m_integrator.read_checkpoint(in);
}

}  // namespace oversea
