#pragma once
// The seed's fast mode (ch. 5.2): one submarine integrated with coefficient
// hydrodynamics, control planes, propeller, ballast blowing and actuators
// driven open loop by command schedules — no flow. It exercises the BDF2
// predictor–corrector the CFD runs use, and offers the same model in explicit
// ODE form for a high-order reference integrator.

#include <memory>
#include <string>

#include "bodies/ActuatedCommand.hpp"
#include "bodies/BallastTanks.hpp"
#include "bodies/CoefficientHydrodynamics.hpp"
#include "bodies/ControlSurfaceLoads.hpp"
#include "bodies/Propeller.hpp"
#include "bodies/RigidBody.hpp"

namespace oversea {

/// Everything a fast manoeuvre needs (plain options: case parsing is sim's).
struct FastManoeuvreOptions {
  std::string name = "submarine";                 ///< labels errors
  CoefficientHydrodynamicsOptions hydrodynamics;  ///< hull with undeflected appendages
  ControlSurfaceOptions control_surfaces;         ///< A.1–A.3
  PropellerOptions propeller;                     ///< A.4–A.8
  /// A.9–A.11; its dry body carries the volume, CB, ρ and g of the whole boat.
  BallastTanksOptions ballast;
  ActuatorOptions stern_plane_actuator;  ///< A.12–A.13 for δs [rad]
  ActuatorOptions rudder_actuator;       ///< for δr [rad]
  ActuatorOptions bow_plane_actuator;    ///< for δb [rad]
  ActuatorOptions speed_actuator;        ///< for the commanded speed u_c [m/s]
  CommandSchedule stern_planes;          ///< δs commands [rad] (Table 5.1)
  CommandSchedule rudder;                ///< δr commands [rad]
  CommandSchedule bow_planes;            ///< δb commands [rad]
  CommandSchedule commanded_speed;       ///< u_c commands [m/s]
  DofMask dof_mask;                      ///< free DOFs (default all six)
  IntegratorOptions integrator;          ///< corrector, tolerances, counts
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
  /// Jacobian refreshed from the model; then the ballast model is told the
  /// new depth and pitch. Returns the last corrector's report.
  CorrectorReport step(Real dt);
  /// Must be called after accepting a step driven by hand through body()
  /// (predict / correct / accept_step), so the ballast sees the new depth.
  void after_step();

  /// Hydrodynamic + control + propeller load [X Y Z K M N] in body axes at
  /// `time` for `state` (the LoadFunction handed to the integrator).
  Vec6 load(Real time, const BodyState& state) const;
  /// Plane deflections at `time` (actuator responses).
  ControlDeflections deflections(Real time) const;
  /// Commanded speed u_c at `time` (actuator response) [m/s].
  Real commanded_speed(Real time) const { return m_speed.value(time); }
  /// Rate ẏ = [ṡ, ẋ0, q̇] of the same model in explicit form, for a reference
  /// integrator: added mass moved into the mass matrix, mass properties from
  /// the ballast model at the state's exact depth and pitch (the BDF2 path
  /// extrapolates them, O(Δt²)).
  Vec13 state_rate(Real time, const Vec13& y) const;

  /// Current state and time.
  const BodyState& state() const { return m_body.state(); }
  Real time() const { return m_body.time(); }
  /// The body (integrator, corrector options, predict/correct by hand).
  RigidBody& body() { return m_body; }
  /// The hull model.
  const CoefficientHydrodynamics& hydrodynamics() const { return m_hydrodynamics; }
  /// The ballast model.
  const BallastTanks& ballast() const { return *m_ballast; }

 private:
  FastManoeuvreOptions m_options;
  CoefficientHydrodynamics m_hydrodynamics;
  ControlSurfaceLoads m_controls;
  Propeller m_propeller;
  ActuatedCommand m_stern_planes, m_rudder, m_bow_planes, m_speed;
  std::unique_ptr<BallastTanks> m_ballast;  // stable address for the mass schedule
  RigidBody m_body;
};

}  // namespace oversea
