#pragma once
// A submarine's subsystems (seed appendix A, F_H = F_CFD + F_control +
// F_propeller, 2.4): control planes, propeller, main ballast tanks and the
// actuators between them and their commands — a schedule (the seed's Table
// 5.1), the autopilot, or a zig-zag rule. Whatever supplies the hull's loads
// (the coefficient model in the fast mode, the flow in a CFD run) adds
// load() to them and takes its mass properties from mass_schedule().

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bodies/ActuatedCommand.hpp"
#include "bodies/Autopilot.hpp"
#include "bodies/BallastTanks.hpp"
#include "bodies/BodyState.hpp"
#include "bodies/ControlSurfaceLoads.hpp"
#include "bodies/Propeller.hpp"
#include "bodies/ZigZagRule.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// An order to the autopilot: keep `value` (depth [m], pitch or heading
/// [rad]) from `time` on (plus the operator's reaction delay), or set the
/// commanded speed [m/s] then (the speed actuator takes it from there).
struct AutopilotOrder {
  enum class Kind { depth, pitch, heading, speed };
  Real time = 0;
  Kind kind = Kind::depth;
  Real value = 0;
};

/// Which plane a zig-zag drives, and the angle it watches.
enum class ZigZagPlane {
  vertical,   ///< stern planes, pitch
  horizontal  ///< rudder, heading change since the start
};

/// The subsystems a body carries; an absent one adds nothing.
struct SubmarineSubsystemsOptions {
  std::optional<ControlSurfaceOptions> control_surfaces;  ///< A.1–A.3
  std::optional<PropellerOptions> propeller;              ///< A.4–A.8
  /// A.9–A.11; its dry body carries the volume, CB, ρ and g of the whole
  /// boat. Without tanks the mass properties are `mass`.
  std::optional<BallastTanksOptions> ballast;
  MassProperties mass;                   ///< the body's, when there is no ballast model
  ActuatorOptions stern_plane_actuator;  ///< A.12–A.13 for δs [rad]
  ActuatorOptions rudder_actuator;       ///< for δr [rad]
  ActuatorOptions bow_plane_actuator;    ///< for δb [rad]
  ActuatorOptions speed_actuator;        ///< for the commanded speed u_c [m/s]
  CommandSchedule stern_planes;          ///< δs commands [rad] (Table 5.1)
  CommandSchedule rudder;                ///< δr commands [rad]
  CommandSchedule bow_planes;            ///< δb commands [rad]
  CommandSchedule commanded_speed;       ///< u_c commands [m/s]
  /// Closed loop: the autopilot and its orders. It drives the stern planes
  /// from its first depth or pitch order on, the rudder from its first
  /// heading order on, the commanded speed from its first speed order on;
  /// the channels' schedules then must have no later tags.
  std::optional<AutopilotOptions> autopilot;
  std::vector<AutopilotOrder> autopilot_orders;
  /// A zig-zag (instead of the schedule of its plane from its start on).
  std::optional<ZigZagOptions> zig_zag;
  ZigZagPlane zig_zag_plane = ZigZagPlane::vertical;

  /// Actuators that follow their commands almost at once (ω 100 rad/s, no
  /// rate limit to speak of): the default of a channel the case leaves out.
  static ActuatorOptions prompt_actuator(Real lower_limit, Real upper_limit);
};

/// The subsystems in action. Non-copyable: the mass schedule it hands out
/// refers to its ballast model.
class SubmarineSubsystems {
 public:
  /// Validates everything (InputError naming `body`). Actuators start at rest
  /// at each schedule's value before `start_time`; the ballast model learns
  /// the initial depth and pitch.
  SubmarineSubsystems(const SubmarineSubsystemsOptions& options, const std::string& body,
                      Real start_time, const BodyState& initial);
  SubmarineSubsystems(const SubmarineSubsystems&) = delete;
  SubmarineSubsystems& operator=(const SubmarineSubsystems&) = delete;

  /// The body's mass properties in time (ballast blowing, or constant).
  MassSchedule mass_schedule() const;
  /// Closed-loop commands from `state` at `time`, sampled once a step
  /// before the predictor (the autopilot and zig-zag are sampled controllers).
  void steer(Real time, const BodyState& state);
  /// Control-plane and propeller load [X Y Z K M N] in body axes at `time`
  /// for `state` (added to the hull's loads).
  Vec6 load(Real time, const BodyState& state) const;
  /// Tells the ballast model the accepted state at `time`.
  void after_step(Real time, const BodyState& state);

  /// Plane deflections at `time` (actuator responses).
  ControlDeflections deflections(Real time) const;
  /// Commanded speed u_c at `time` (the speed actuator's response) [m/s].
  Real commanded_speed(Real time) const { return m_speed.value(time); }
  /// Propeller revolutions n at `time` [1/s] (A.8); 0 without a propeller.
  Real propeller_revolutions(Real time) const;
  /// Propeller load [X_P 0 0 K_P 0 0] at `time` for `state` (zero without one).
  Vec6 propeller_load(Real time, const BodyState& state) const;
  /// Times at which the zig-zag reversed its plane (empty without one).
  std::vector<Real> zig_zag_switch_times() const;
  /// The ballast model, if any.
  const BallastTanks* ballast() const { return m_ballast.get(); }
  /// Writes everything a restart needs: the commands issued so far, the
  /// autopilot's loops and pending orders, the zig-zag's state, the tanks'.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote, on subsystems built from the
  /// same options (InputError if the checkpoint's subsystems differ).
  void read_checkpoint(BinaryReader& in);
  /// The options in use.
  const SubmarineSubsystemsOptions& options() const { return m_options; }

 private:
  SubmarineSubsystemsOptions m_options;
  std::optional<ControlSurfaceLoads> m_controls;
  std::optional<Propeller> m_propeller;
  ActuatedCommand m_stern_planes, m_rudder, m_bow_planes, m_speed;
  std::unique_ptr<BallastTanks> m_ballast;  // stable address for the mass schedule
  std::optional<Autopilot> m_autopilot;
  Real m_autopilot_planes_from = std::numeric_limits<Real>::infinity();
  Real m_autopilot_rudder_from = std::numeric_limits<Real>::infinity();
  std::vector<AutopilotOrder> m_speed_orders;  // pending, by effective time
  std::optional<ZigZagRule> m_zig_zag;
  bool m_zig_zag_started = false;
  Real m_zig_zag_heading0 = 0;
};

}  // namespace oversea
