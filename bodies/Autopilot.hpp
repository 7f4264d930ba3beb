#pragma once
// Depth, pitch and heading keeping for a submarine: PID loops from depth
// error to a pitch command to the stern planes, and from heading error to the
// rudder, with an operator's reaction delay to new orders (seed ch. 7.2 asks
// for autopilot and operator response; the seed itself steered open loop).

#include <numbers>
#include <vector>

#include "bodies/BodyTypes.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// Gains of one PID loop; the derivative acts on the measured rate, not on
/// the error, so a new order gives no derivative kick.
struct PidGains {
  Real proportional = 0;  ///< output per unit error
  Real integral = 0;      ///< output per unit error·s
  Real derivative = 0;    ///< output per unit error rate
};

/// Options of the autopilot. Angles in rad, depth in m (positive down).
struct AutopilotOptions {
  PidGains depth;    ///< depth error [m] → pitch command [rad]
  PidGains pitch;    ///< pitch error [rad] → moment demand, made a stern-plane angle [rad]
  PidGains heading;  ///< heading error [rad] → moment demand, made a rudder angle [rad]
  Real max_pitch_command = std::numbers::pi / 9;  ///< |θ_c| from depth keeping, 20° [rad]
  Real stern_plane_limit = std::numbers::pi / 6;  ///< |δs| output [rad]
  Real rudder_limit = std::numbers::pi / 6;       ///< |δr| output [rad]
  /// Plane angle per unit moment demand: −1 when a positive plane angle gives
  /// a negative moment (SUBOFF convention: M'_δs < 0, N'_δr < 0).
  Real stern_plane_sign = -1;
  Real rudder_sign = -1;
  /// Time from an order to the autopilot acting on it [s] (operator response).
  Real reaction_delay = 0;

  /// InputError naming the option unless the gains are finite, the limits
  /// positive, the signs ±1 and the delay ≥ 0.
  void validate() const;
};

/// What the autopilot measures, from the body's state (inertial depth, Euler angles).
struct AutopilotMeasurement {
  Real depth = 0;         ///< z0 [m]
  Real depth_rate = 0;    ///< ż0 [m/s]
  Real pitch = 0;         ///< θ [rad]
  Real pitch_rate = 0;    ///< θ̇ [rad/s]
  Real heading = 0;       ///< ψ [rad]
  Real heading_rate = 0;  ///< ψ̇ [rad/s]
};

/// Plane commands (to the actuators) and the inner loop's set-point.
struct AutopilotOutput {
  Real stern_planes = 0;   ///< δs command [rad], clipped
  Real rudder = 0;         ///< δr command [rad], clipped
  Real pitch_command = 0;  ///< θ_c in use [rad] (from depth keeping or a pitch order)
};

/// Sampled PID autopilot: call update() once per time step with the
/// accepted (or predicted) state — not inside a corrector loop — and hold the
/// output for the step. The integrals use the interval since the previous
/// update(), and stop integrating while the output is saturated in the
/// direction of the error (anti-windup). An order given at t takes effect at
/// t + reaction_delay, so for a plant at rest the response is the undelayed
/// one shifted by the delay. Until the first order a channel is idle and
/// commands zero deflection.
class Autopilot {
 public:
  /// Validates `options` (InputError).
  explicit Autopilot(const AutopilotOptions& options);

  /// Keep depth `depth` [m] from `time` + delay (replaces a pitch order).
  void order_depth(Real time, Real depth);
  /// Keep pitch `pitch` [rad] from `time` + delay (replaces a depth order).
  void order_pitch(Real time, Real pitch);
  /// Keep heading `heading` [rad] from `time` + delay.
  void order_heading(Real time, Real heading);
  /// Plane commands at `time` (non-decreasing between calls) for `measured`.
  AutopilotOutput update(Real time, const AutopilotMeasurement& measured);
  /// The options in use.
  const AutopilotOptions& options() const { return m_options; }

  /// Writes the pending orders, the loops' set-points and integrals.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote.
  void read_checkpoint(BinaryReader& in);

 private:
  enum class Kind { depth, pitch, heading };
  struct Order {
    Real effective_time;
    Kind kind;
    Real value;
  };
  struct Loop {
    bool active = false;
    Real set_point = 0;
    Real integral = 0;
  };
  void order(Real time, Kind kind, Real value);
  static Real pid(Loop& loop, const PidGains& gains, Real error, Real rate_of_error, Real dt,
                  Real limit);

  AutopilotOptions m_options;
  std::vector<Order> m_orders;  // pending, in order of effective time
  Loop m_depth, m_pitch, m_heading;
  bool m_started = false;
  Real m_last_time = 0;
};

}  // namespace oversea
