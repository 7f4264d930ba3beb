#pragma once
// Second-order response of a control surface or of the commanded speed to a
// command, with a rate limit (seed appendix A.4, eqs A.12–A.13, Watt's model).

#include <numbers>

#include "bodies/BodyTypes.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// Dynamics and limits of one actuated quantity δ (a plane angle [rad], or
/// the commanded speed u_c [m/s] driving the propeller).
struct ActuatorOptions {
  Real natural_frequency = 0;  ///< ω_max [rad/s], the response's frequency when not rate limited
  Real damping_ratio = 0.7;    ///< ζ, in (0, 1) (A.13 is the underdamped solution)
  Real rate_limit = 0;         ///< |dδ/dt|_RL [unit/s]
  Real lower_limit =
      -std::numbers::pi / 6;  ///< smallest δ (commands and the response are clipped) [unit]
  Real upper_limit = std::numbers::pi / 6;  ///< largest δ [unit]

  /// InputError naming the option unless ω_max > 0, 0 < ζ < 1, the rate limit
  /// > 0 and lower_limit < upper_limit, all finite.
  void validate() const;
};

/// δ(t) after the last command, in closed form (A.13):
///   δ = δc − (δc − δ0)/sin β · e^{−ζω(t−t0)} sin(√(1−ζ²) ω (t−t0) + β),
/// written here in the equivalent cos/sin form, which stays finite when
/// δc = δ0 but the rate is not zero. A new command at t0 starts from the
/// current δ0 = δ(t0) and δ̇0 = δ̇(t0) (β matches the rate), so δ and δ̇ are
/// continuous across the hand-over. ω is ω_max unless the response's peak
/// rate would exceed the rate limit; then ω is lowered (bisection on the
/// closed-form peak rate) until the peak rate equals the limit, as the seed
/// describes — the response meets its rate limit at one instant and is below
/// it elsewhere (ω is floored at ω_max/100: a command arriving exactly at a
/// rate peak, where no ω keeps below the limit, then exceeds it by a hair
/// instead of ramping forever). The seed's model is not a rate-saturated
/// servo: a large step is slowed as a whole, not run at the limit rate.
/// Because it is a closed form, δ can be evaluated at any time
/// after the command (Runge–Kutta stages, corrector iterates) with no
/// dependence on the caller's time step. Commands are clipped to the limits;
/// an overshoot beyond a limit is held at the limit (a mechanical stop) with
/// zero rate.
class Actuator {
 public:
  /// Starts at rest at `initial_value` (clipped) with that as the command,
  /// from time `time` [s]. Validates `options`.
  Actuator(const ActuatorOptions& options, Real initial_value, Real time = 0);

  /// Issues command `target` at `time` (≥ the last command time; InputError
  /// otherwise). A repeated equal command is ignored, so a driver may call
  /// this every step with a schedule's value.
  void command(Real time, Real target);
  /// δ at `time` ≥ the last command time [unit].
  Real value(Real time) const;
  /// dδ/dt at `time` [unit/s].
  Real rate(Real time) const;
  /// The current (clipped) command δc.
  Real target() const { return m_target; }
  /// ω in use since the last command [rad/s].
  Real frequency() const { return m_frequency; }
  /// Time of the last command [s].
  Real command_time() const { return m_time; }
  /// Peak |dδ/dt| over t ≥ t0 of the response from (δ0, δ̇0) to δc at ω
  /// (closed form: the larger of |δ̇0| and the first extremum).
  static Real peak_rate(Real initial_value, Real initial_rate, Real target, Real frequency,
                        Real damping_ratio);

  /// Writes the response's state (the command in force, its start and ω).
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote (the options stay this one's).
  void read_checkpoint(BinaryReader& in);

 private:
  Real unclipped(Real time) const;
  Real unclipped_rate(Real time) const;

  ActuatorOptions m_options;
  Real m_time = 0;        // t0 of the current command
  Real m_start = 0;       // δ0
  Real m_start_rate = 0;  // δ̇0
  Real m_target = 0;      // δc
  Real m_frequency = 0;   // ω
};

}  // namespace oversea
