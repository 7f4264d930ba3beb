#pragma once
// One body in the time loop: prescribed or free by its schedule, integrated
// by the BDF2 predictor–corrector when free. The driver calls the same
// predict / correct / accept_step sequence for every body, whatever its mode.

#include <string>

#include "bodies/Bdf2PredictorCorrector.hpp"
#include "bodies/MotionSchedule.hpp"

namespace oversea {

/// Rigid body with a motion schedule. While prescribed, predict() sets the
/// prescribed state at the new time, correct() changes nothing (reports
/// converged), and accept_step() feeds that state to the integrator. The
/// first free step after a release is BDF1 from the prescribed state at the
/// release (Bdf2PredictorCorrector::restart_history), then BDF2.
class RigidBody {
 public:
  /// See Bdf2PredictorCorrector; `schedule` decides the mode per step.
  RigidBody(std::string name, MassSchedule mass, const DofMask& mask,
            const IntegratorOptions& options, MotionSchedule schedule = {});

  /// Starts at `time` from `state`, or from the prescribed state if the
  /// schedule is prescribed at `time` (then `state` is ignored).
  void initialise(Real time, const BodyState& state);
  /// Starts at `time` from the prescribed state (InputError if the schedule
  /// is free at `time`).
  void initialise(Real time);
  /// Predicted (or prescribed) state at time() + dt.
  const BodyState& predict(Real dt);
  /// One corrector with the load at the current state (no-op if prescribed).
  CorrectorReport correct(const Vec6& hydrodynamic_load);
  /// Whether the driver should call correct() again.
  bool wants_more_correctors(const CorrectorReport& last) const;
  /// Commits the step.
  void accept_step();
  /// predict, correct until converged (free) or once (prescribed), accept.
  CorrectorReport advance(Real dt, const LoadFunction& load);

  /// Mode of the pending step, or of the last accepted one.
  MotionMode mode() const { return m_mode; }
  /// Current state (iterate while a step is pending).
  const BodyState& state() const;
  /// Time of state() [s].
  Real time() const { return m_prescribed_pending ? m_prescribed_time : m_integrator.time(); }
  /// Name given at construction.
  const std::string& name() const { return m_name; }
  /// The integrator (options, mass properties, Jacobian estimate).
  Bdf2PredictorCorrector& integrator() { return m_integrator; }
  const Bdf2PredictorCorrector& integrator() const { return m_integrator; }

  /// Writes the mode and the integrator's levels between steps (a
  /// checkpoint); std::logic_error while a step is pending.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote, on a body built from the same
  /// case: the next step continues bit for bit.
  void read_checkpoint(BinaryReader& in);

 private:
  std::string m_name;
  Bdf2PredictorCorrector m_integrator;
  MotionSchedule m_schedule;
  MotionMode m_mode = MotionMode::free;
  bool m_prescribed_pending = false;
  Real m_prescribed_time = 0;
  BodyState m_prescribed_state;
};

}  // namespace oversea
