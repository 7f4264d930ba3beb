#include "bodies/Bdf2PredictorCorrector.hpp"

#include <cmath>
#include <stdexcept>

#include "bodies/NewtonCorrector.hpp"
#include "bodies/RigidBodyEquations.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

Vec13 rate_of(const BodyState& s) {
  Vec13 rate;
  rate.head<6>() = s.acceleration;
  rate.segment<3>(6) = position_rate(s.attitude, s.velocity);
  rate.tail<4>() = quaternion_rate(s.attitude, s.velocity.tail<3>());
  return rate;
}

// Eigen's fixed-size vectors are written element by element: the stream
// takes only trivially copyable types.
template <class V>
void write_vector(BinaryWriter& out, const V& v) {
  for (int i = 0; i < v.size(); ++i)
    out.value(v[i]);
}

template <class V>
void read_vector(BinaryReader& in, V& v) {
  for (int i = 0; i < v.size(); ++i)
    v[i] = in.value<Real>();
}

void write_state(BinaryWriter& out, const BodyState& s) {
  write_vector(out, s.position);
  write_vector(out, s.attitude.coeffs());
  write_vector(out, s.velocity);
  write_vector(out, s.acceleration);
}

BodyState read_state(BinaryReader& in) {
  BodyState s;
  read_vector(in, s.position);
  Vec4 q;
  read_vector(in, q);
  s.attitude.coeffs() = q;
  read_vector(in, s.velocity);
  read_vector(in, s.acceleration);
  return s;
}

}  // namespace

Bdf2PredictorCorrector::Bdf2PredictorCorrector(std::string name, MassSchedule mass,
                                               const DofMask& mask,
                                               const IntegratorOptions& options)
    : m_name(std::move(name)), m_mass(std::move(mass)), m_mask(mask), m_options(options) {
  require_input(static_cast<bool>(m_mass), "body '" + m_name + "': no mass properties given");
  m_options.validate(m_name);
  m_corrector = make_corrector(m_options);
}

void Bdf2PredictorCorrector::require_step(bool pending, const char* call) const {
  if (!m_initialised)
    throw std::logic_error("body '" + m_name + "': " + call + " before initialise()");
  if (m_pending != pending)
    throw std::logic_error("body '" + m_name + "': " + call +
                           (pending ? " without a pending step (call predict first)"
                                    : " while a step is pending (call accept_step first)"));
}

void Bdf2PredictorCorrector::initialise(Real time, const BodyState& state) {
  require_input(std::isfinite(time), "body '" + m_name + "': initial time must be finite");
  require_input(state.position.allFinite() && state.velocity.allFinite() &&
                    state.acceleration.allFinite() && state.attitude.coeffs().allFinite() &&
                    state.attitude.norm() > 0,
                "body '" + m_name + "': initial state must be finite with a non-zero quaternion");
  m_properties = m_mass(time);
  m_properties.validate(m_name);
  BodyState s = state;
  s.attitude.normalize();
  s.acceleration = m_mask.apply(s.acceleration);
  m_level = {time, pack_state(s), rate_of(s)};
  m_has_previous = false;
  m_pending = false;
  m_initialised = true;
  m_state = s;
}

const BodyState& Bdf2PredictorCorrector::predict(Real dt) {
  require_step(false, "predict()");
  if (!(std::isfinite(dt) && dt > 0))
    throw InputError("body '" + m_name + "': time step must be positive and finite [s], got " +
                     std::to_string(dt));
  m_new_time = m_level.time + dt;
  m_properties = m_mass(m_new_time);
  m_properties.validate(m_name);

  Vec13 history, rate;
  Real beta;
  if (m_has_previous) {
    // Variable-step BDF2, ω = Δt_n / Δt_{n−1}; ω = 1 gives the seed's 3.2/3.3:
    // y = 4/3 y_n − 1/3 y_{n−1} + 2/3 Δt ẏ.
    const Real w = dt / (m_level.time - m_previous.time);
    const Real d = 1 + 2 * w;
    history = (1 + w) * (1 + w) / d * m_level.y - w * w / d * m_previous.y;
    beta = dt * (1 + w) / d;
    // Seed 3.1: accelerations held, velocities extrapolated linearly.
    rate.head<6>() = m_level.rate.head<6>();
    rate.tail<7>() =
        m_level.rate.tail<7>() + w * (m_level.rate.tail<7>() - m_previous.rate.tail<7>());
  } else {
    history = m_level.y;
    beta = dt;
    rate = m_level.rate;
  }
  rate.head<6>() = m_mask.apply(rate.head<6>());
  // A fixed DOF's velocity is y_n exactly (the BDF weights sum to 1 only up
  // to round-off, which would let it drift over thousands of steps).
  for (int i = 0; i < 6; ++i)
    if (!m_mask.is_free(i))
      history(i) = m_level.y(i);
  m_equations.emplace(m_properties, m_mask, history, beta);
  m_rate = rate;
  m_iteration = 0;
  m_pending = true;
  m_state = unpack_state(m_equations->state_of(m_rate), m_rate.head<6>());
  return m_state;
}

CorrectorReport Bdf2PredictorCorrector::correct(const Vec6& hydrodynamic_load) {
  require_step(true, "correct()");
  if (!hydrodynamic_load.allFinite())
    throw NumericalError("body '" + m_name + "': hydrodynamic load is not finite at t = " +
                         std::to_string(m_new_time) + " s");
  const Vec13 next = m_corrector->next_rate(*m_equations, m_rate, hydrodynamic_load, m_iteration);
  if (!next.allFinite())
    throw NumericalError(
        "body '" + m_name + "': " + m_corrector->name() +
        " corrector produced a non-finite state at t = " + std::to_string(m_new_time) +
        " s (corrector " + std::to_string(m_iteration + 1) + ")");
  const Vec13 y_old = m_equations->state_of(m_rate);
  const Vec13 y_new = m_equations->state_of(next);
  CorrectorReport r;
  r.iteration = ++m_iteration;
  r.position_increment = (y_new.segment<3>(6) - y_old.segment<3>(6)).norm();
  r.angle_increment = rotation_angle_between(attitude_of(y_old), attitude_of(y_new));
  r.velocity_increment = (y_new.head<3>() - y_old.head<3>()).cwiseAbs().maxCoeff();
  r.angular_rate_increment = (y_new.segment<3>(3) - y_old.segment<3>(3)).cwiseAbs().maxCoeff();
  r.acceleration_increment = (next.head<3>() - m_rate.head<3>()).cwiseAbs().maxCoeff();
  r.converged = r.position_increment <= m_options.position_tolerance &&
                r.angle_increment <= m_options.angle_tolerance &&
                r.velocity_increment <= m_options.velocity_tolerance &&
                r.angular_rate_increment <= m_options.angular_rate_tolerance;
  m_rate = next;
  m_state = unpack_state(y_new, m_rate.head<6>());
  return r;
}

bool Bdf2PredictorCorrector::wants_more_correctors(const CorrectorReport& last) const {
  if (last.iteration < m_options.min_correctors)
    return true;
  return !last.converged && last.iteration < m_options.max_correctors;
}

void Bdf2PredictorCorrector::push_level(Real time, Vec13 y, Vec13 rate) {
  Vec4 q = y.tail<4>();
  const Real norm = q.norm();
  q /= norm;
  rate.tail<4>() /= norm;
  // q and −q are the same attitude; BDF2 needs consecutive levels on the same
  // side of the sphere.
  if (q.dot(m_level.y.tail<4>()) < 0) {
    q = -q;
    rate.tail<4>() = -rate.tail<4>();
  }
  y.tail<4>() = q;
  m_previous = m_level;
  m_has_previous = true;
  m_level = {time, y, rate};
}

void Bdf2PredictorCorrector::accept_step() {
  require_step(true, "accept_step()");
  push_level(m_new_time, m_equations->state_of(m_rate), m_rate);
  m_pending = false;
  m_equations.reset();
  m_state = unpack_state(m_level.y, m_level.rate.head<6>());
}

void Bdf2PredictorCorrector::impose_step(Real time, const BodyState& state) {
  require_step(false, "impose_step()");
  if (!(time > m_level.time))
    throw InputError("body '" + m_name + "': imposed state at t = " + std::to_string(time) +
                     " s is not after t = " + std::to_string(m_level.time) + " s");
  m_properties = m_mass(time);
  m_properties.validate(m_name);
  push_level(time, pack_state(state), rate_of(state));
  m_state = unpack_state(m_level.y, m_level.rate.head<6>());
}

CorrectorReport Bdf2PredictorCorrector::advance(Real dt, const LoadFunction& load) {
  predict(dt);
  CorrectorReport r;
  do {
    r = correct(load(m_new_time, m_state));
  } while (wants_more_correctors(r));
  if (!r.converged && m_options.require_convergence)
    throw NumericalError("body '" + m_name + "': " + m_corrector->name() +
                         " corrector did not converge in " + std::to_string(r.iteration) +
                         " iterations at t = " + std::to_string(m_new_time) +
                         " s (last increments: position " + std::to_string(r.position_increment) +
                         " m, angle " + std::to_string(r.angle_increment) + " rad)");
  accept_step();
  return r;
}

void Bdf2PredictorCorrector::restart_history() {
  require_step(false, "restart_history()");
  m_has_previous = false;
}

void Bdf2PredictorCorrector::set_load_derivatives(const HydrodynamicDerivatives& derivatives) {
  m_options.newton_derivatives = derivatives;
  if (auto* newton = dynamic_cast<NewtonCorrector*>(m_corrector.get()))
    newton->set_load_derivatives(derivatives);
}

void Bdf2PredictorCorrector::write_checkpoint(BinaryWriter& out) const {
  require_step(false, "write_checkpoint()");
  out.tag("bdf2-body-v1");
  for (const Level* level : {&m_level, &m_previous}) {
    out.value(level->time);
    write_vector(out, level->y);
    write_vector(out, level->rate);
  }
  out.value(static_cast<std::int8_t>(m_has_previous));
  write_state(out, m_state);
}

void Bdf2PredictorCorrector::read_checkpoint(BinaryReader& in) {
  in.expect_tag("bdf2-body-v1");
  for (Level* level : {&m_level, &m_previous}) {
    level->time = in.value<Real>();
    read_vector(in, level->y);
    read_vector(in, level->rate);
  }
  m_has_previous = in.value<std::int8_t>() != 0;
  m_state = read_state(in);
  require_input(std::isfinite(m_level.time) && m_level.y.allFinite() && m_level.rate.allFinite(),
                "body '" + m_name + "': the checkpoint's state is not finite");
  m_properties = m_mass(m_level.time);
  m_properties.validate(m_name);
  m_pending = false;
  m_equations.reset();
  m_initialised = true;
}

}  // namespace oversea
