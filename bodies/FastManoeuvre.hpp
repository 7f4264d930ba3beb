#pragma once
// The seed's fast mode (ch. 5.2): one submarine integrated with coefficient
// hydrodynamics and its subsystems (control planes, propeller, ballast
// blowing, actuators driven by command schedules, the autopilot or a zig-zag
// rule) — no flow. It exercises the BDF2 predictor–corrector the CFD runs
// use, and offers the open-loop model in explicit ODE form for a high-order
// reference integrator.

#include <memory>
#include <string>
#include <vector>

#include "bodies/CoefficientHydrodynamics.hpp"
#include "bodies/RigidBody.hpp"
#include "bodies/SubmarineSubsystems.hpp"

namespace oversea {

/// Roll stability of the moment (seed 5.2–5.5), for the history.
struct RollStabilityReport {
  Real dK_dPhi = 0;           ///< ∂K'/∂Φ at Φ = 0 and the current incidence [1/rad]
  Real margin = 0;            ///< B·BG·cos θ − ½ρL³U²·∂K'/∂Φ [N m/rad], < 0 unstable
  Real index = 0;             ///< U_S [m/s] (5.3), < 0 unstable
  Real equilibrium_roll = 0;  ///< φ_E [rad] (5.5); NaN when no stable equilibrium or beyond ±90°
  Real propeller_torque = 0;  ///< K_P [N m]
};

/// Everything a fast manoeuvre needs (plain options: case parsing is sim's).
struct FastManoeuvreOptions {
  std::string name = "submarine";                 ///< labels errors
  CoefficientHydrodynamicsOptions hydrodynamics;  ///< hull with undeflected appendages
  SubmarineSubsystemsOptions subsystems;          ///< planes, propeller, tanks, actuators, commands
  DofMask dof_mask;                               ///< free DOFs (default all six)
  IntegratorOptions integrator;                   ///< corrector, tolerances, counts
  /// Newton's hydrodynamic Jacobian is the coefficient model's (added mass,
  /// damping at the step's starting velocity) times this factor; the seed
  /// tested 0.5 and 2.0 (its Fig. 5.1). Controls and propeller are left out
  /// of the Jacobian (they change the convergence rate, not the answer).
  Real jacobian_scale = 1;
};

/// A submarine in the fast mode. Non-copyable: the integrator's mass
/// schedule refers to the ballast model owned here.
class FastManoeuvre {
 public:
  /// Validates everything (InputError). Actuators start at rest at each
  /// schedule's value before `start_time`; tags at or after it are commands.
  FastManoeuvre(const FastManoeuvreOptions& options, Real start_time, const BodyState& initial);
  FastManoeuvre(const FastManoeuvre&) = delete;
  FastManoeuvre& operator=(const FastManoeuvre&) = delete;

  /// One BDF2 predictor–corrector step (RigidBody::advance) with the Newton
  /// Jacobian refreshed from the model; the autopilot or zig-zag rule first
  /// samples the state at the step's start and commands the actuators; after
  /// it the ballast model is told the new depth and pitch. Returns the last
  /// corrector's report.
  CorrectorReport step(Real dt);
  /// Closed-loop commands from the state at the current time (step() calls
  /// it; a driver stepping by hand through body() calls it before predict).
  void steer() { m_subsystems->steer(time(), state()); }
  /// Must be called after accepting a step driven by hand through body()
  /// (predict / correct / accept_step), so the ballast sees the new depth.
  void after_step() { m_subsystems->after_step(time(), state()); }

  /// Hydrodynamic + control + propeller load [X Y Z K M N] in body axes at
  /// `time` for `state` (the LoadFunction handed to the integrator).
  Vec6 load(Real time, const BodyState& state) const;
  /// Plane deflections at `time` (actuator responses).
  ControlDeflections deflections(Real time) const { return m_subsystems->deflections(time); }
  /// Commanded speed u_c at `time` (actuator response) [m/s].
  Real commanded_speed(Real time) const { return m_subsystems->commanded_speed(time); }
  /// Propeller revolutions n at `time` [1/s] (A.8).
  Real propeller_revolutions(Real time) const { return m_subsystems->propeller_revolutions(time); }
  /// Propeller load [X_P 0 0 K_P 0 0] at `time` for `state`.
  Vec6 propeller_load(Real time, const BodyState& state) const {
    return m_subsystems->propeller_load(time, state);
  }
  /// Rate ẏ = [ṡ, ẋ0, q̇] of the same model in explicit form, for a reference
  /// integrator: added mass moved into the mass matrix, mass properties from
  /// the ballast model at the state's exact depth and pitch (the BDF2 path
  /// extrapolates them, O(Δt²)). Open loop only (no autopilot or zig-zag).
  Vec13 state_rate(Real time, const Vec13& y) const;
  /// Roll stability at the current state (mass properties of the last step).
  RollStabilityReport roll_stability() const;
  /// Times at which the zig-zag reversed its plane (empty without one).
  std::vector<Real> zig_zag_switch_times() const { return m_subsystems->zig_zag_switch_times(); }

  /// Current state and time.
  const BodyState& state() const { return m_body.state(); }
  Real time() const { return m_body.time(); }
  /// The body (integrator, corrector options, predict/correct by hand).
  RigidBody& body() { return m_body; }
  /// The hull model.
  const CoefficientHydrodynamics& hydrodynamics() const { return m_hydrodynamics; }
  /// The subsystems.
  const SubmarineSubsystems& subsystems() const { return *m_subsystems; }

 private:
  FastManoeuvreOptions m_options;
  CoefficientHydrodynamics m_hydrodynamics;
  std::unique_ptr<SubmarineSubsystems> m_subsystems;  // stable address for the mass schedule
  RigidBody m_body;
};

}  // namespace oversea
