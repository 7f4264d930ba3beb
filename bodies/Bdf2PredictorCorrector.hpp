#pragma once
// The seed's implicit predictor–corrector for one free body (ch. 3.1): BDF2
// (variable step) on the 13-vector y = [s, x0, quaternion], a constant-
// acceleration predictor and Newton or relaxed fixed-point correctors.

#include <memory>
#include <optional>
#include <string>

#include "bodies/BodyState.hpp"
#include "bodies/CorrectorMethod.hpp"
#include "bodies/CorrectorReport.hpp"
#include "bodies/DofMask.hpp"
#include "bodies/IntegratorOptions.hpp"
#include "bodies/LoadFunction.hpp"
#include "bodies/MassProperties.hpp"
#include "bodies/RigidBodyStepEquations.hpp"
#include "core/BinaryStream.hpp"

namespace oversea {

/// Time integrator of one rigid body. Use in a CFD time step:
///   predict(dt); loop { loads at state(); correct(loads); stop when
///   converged } ; accept_step();
/// or advance(dt, loads) standalone. Between predict() and accept_step() the
/// state() is the current iterate at the new time level.
///
/// - First step (one level of history): BDF1 (implicit Euler) with the
///   predictor holding ẏ; its O(Δt²) local error keeps the global error O(Δt²).
/// - Quaternion: its four components are integrated by BDF2 like any other
///   state; evaluations use q/|q|, and the accepted q is renormalised (the
///   drift from |q| = 1 per step is of the order of the local truncation error,
///   so the order is kept; checked by the tests).
/// - Fixed DOFs (mask) keep their velocity: ṡ_k = 0.
/// - No allocation per step: all values are fixed-size.
class Bdf2PredictorCorrector {
 public:
  /// `name` labels errors; `mass` gives the mass properties at each time
  /// level; options are validated (InputError).
  Bdf2PredictorCorrector(std::string name, MassSchedule mass, const DofMask& mask,
                         const IntegratorOptions& options);

  /// Starts from `state` at `time` (its acceleration seeds the predictor;
  /// zero is fine). Discards any history.
  void initialise(Real time, const BodyState& state);
  /// Predicts the state at time() + dt (seed 3.1–3.2); InputError unless
  /// dt > 0. Returns the predicted state.
  const BodyState& predict(Real dt);
  /// One corrector with `hydrodynamic_load` evaluated at the current state()
  /// (and its acceleration). Updates state() and reports the increment.
  /// NumericalError if the load or the new state is not finite.
  CorrectorReport correct(const Vec6& hydrodynamic_load);
  /// Whether a driver following the options' min/max correctors should call
  /// correct() again after `last`.
  bool wants_more_correctors(const CorrectorReport& last) const;
  /// Commits the current iterate as the new time level and shifts history.
  void accept_step();
  /// Commits a level whose state is given, not integrated (a prescribed
  /// step), so a later release starts with a full BDF2 history. `time` must
  /// be after the last level; no step may be pending.
  void impose_step(Real time, const BodyState& state);
  /// Forgets level n − 1, so the next step is BDF1 again. For a known
  /// discontinuity in the acceleration (a release from prescribed motion),
  /// where BDF2 across the kink leaves an O(Δt) velocity error that never
  /// decays, while one BDF1 step costs only O(Δt²).
  void restart_history();
  /// predict(dt); correct with `load` until converged or max_correctors;
  /// accept_step(). Returns the last corrector's report; NumericalError if
  /// options require convergence and it was not reached.
  CorrectorReport advance(Real dt, const LoadFunction& load);

  /// Current state: the iterate while a step is pending, else the last level.
  const BodyState& state() const { return m_state; }
  /// Time of state() [s].
  Real time() const { return m_pending ? m_new_time : m_level.time; }
  /// Whether predict() was called and accept_step() not yet.
  bool step_pending() const { return m_pending; }
  /// Mass properties at time() (evaluated at initialise and each predict).
  const MassProperties& mass_properties() const { return m_properties; }
  /// Replaces the Newton Jacobian's hydrodynamic estimate (no effect on the
  /// relaxed fixed point).
  void set_load_derivatives(const HydrodynamicDerivatives& derivatives);
  /// The options in use.
  const IntegratorOptions& options() const { return m_options; }
  /// The DOF mask.
  const DofMask& dof_mask() const { return m_mask; }

  /// Writes the time levels and the state between steps (a checkpoint), so
  /// that read_checkpoint() on an integrator built with the same options
  /// continues bit for bit. std::logic_error while a step is pending.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote (mass properties re-evaluated at
  /// the level's time); InputError naming the body on a malformed record.
  void read_checkpoint(BinaryReader& in);

 private:
  struct Level {
    Real time = 0;
    Vec13 y = Vec13::Zero();
    Vec13 rate = Vec13::Zero();
  };
  void push_level(Real time, Vec13 y, Vec13 rate);
  void require_step(bool pending, const char* call) const;

  std::string m_name;
  MassSchedule m_mass;
  DofMask m_mask;
  IntegratorOptions m_options;
  std::unique_ptr<CorrectorMethod> m_corrector;
  MassProperties m_properties;

  bool m_initialised = false;
  Level m_level;     // level n (last accepted)
  Level m_previous;  // level n − 1, valid if m_has_previous
  bool m_has_previous = false;

  bool m_pending = false;
  Real m_new_time = 0;
  std::optional<RigidBodyStepEquations> m_equations;
  Vec13 m_rate = Vec13::Zero();  // ẏ iterate at the new level
  int m_iteration = 0;
  BodyState m_state;
};

}  // namespace oversea
