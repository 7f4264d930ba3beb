#pragma once
// The seed's fast mode (ch. 5.2): one submarine integrated with coefficient
// hydrodynamics, control planes, propeller, ballast blowing and actuators
// driven by command schedules (open loop, the seed's Table 5.1), by an
// autopilot or by a zig-zag rule (closed loop, sampled once a step) — no
// flow. It exercises the BDF2 predictor–corrector the CFD runs use, and
// offers the open-loop model in explicit ODE form for a high-order reference
// integrator.

#include <limits>
#include <memory>
#include <string>

#include <optional>
#include <vector>

#include "bodies/ActuatedCommand.hpp"
#include "bodies/Autopilot.hpp"
#include "bodies/BallastTanks.hpp"
#include "bodies/CoefficientHydrodynamics.hpp"
#include "bodies/ControlSurfaceLoads.hpp"
#include "bodies/Propeller.hpp"
#include "bodies/RigidBody.hpp"
#include "bodies/ZigZagRule.hpp"

namespace oversea {

/// An order to the autopilot: keep `value` (depth [m], pitch or heading
/// [rad]) from `time` on (plus the operator's reaction delay).
struct AutopilotOrder {
  enum class Kind { depth, pitch, heading };
  Real time = 0;
  Kind kind = Kind::depth;
  Real value = 0;
};

/// Which plane a zig-zag drives, and the angle it watches.
enum class ZigZagPlane {
  vertical,   ///< stern planes, pitch
  horizontal  ///< rudder, heading change since the start
};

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
  /// Closed loop: the autopilot and its orders. It drives the stern planes
  /// from its first depth or pitch order on, the rudder from its first
  /// heading order on; the channels' schedules then must have no later tags.
  std::optional<AutopilotOptions> autopilot;
  std::vector<AutopilotOrder> autopilot_orders;
  /// A zig-zag (instead of the schedule of its plane from its start on).
  std::optional<ZigZagOptions> zig_zag;
  ZigZagPlane zig_zag_plane = ZigZagPlane::vertical;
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
  void steer();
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

  /// Propeller revolutions n at `time` [1/s] (A.8).
  Real propeller_revolutions(Real time) const;
  /// Propeller load [X_P 0 0 K_P 0 0] at `time` for `state`.
  Vec6 propeller_load(Real time, const BodyState& state) const;
  /// Roll stability at the current state (mass properties of the last step).
  RollStabilityReport roll_stability() const;
  /// Times at which the zig-zag reversed its plane (empty without one).
  std::vector<Real> zig_zag_switch_times() const;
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
  std::optional<Autopilot> m_autopilot;
  Real m_autopilot_planes_from = std::numeric_limits<Real>::infinity();
  Real m_autopilot_rudder_from = std::numeric_limits<Real>::infinity();
  std::optional<ZigZagRule> m_zig_zag;
  bool m_zig_zag_started = false;
  Real m_zig_zag_heading0 = 0;
};

}  // namespace oversea
