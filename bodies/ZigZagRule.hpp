#pragma once
// The zig-zag manoeuvre's switching rule (ITTC's Z-test; in the vertical
// plane with the stern planes and pitch, in the horizontal plane with the
// rudder and heading): deflect a plane until the angle it turns reaches the
// switch angle, then deflect it the other way, and so on.

#include <vector>

#include "bodies/BodyTypes.hpp"

namespace oversea {

class BinaryWriter;
class BinaryReader;

/// Angles in rad, times in s.
struct ZigZagOptions {
  Real deflection = 0;    ///< |δ| commanded [rad], > 0
  Real switch_angle = 0;  ///< |angle| at which the deflection reverses [rad], > 0
  Real start_time = 0;    ///< first command [s]
  /// Sign of the plane angle that turns the angle positive: −1 for SUBOFF's
  /// conventions (δs < 0 pitches the bow up, δr < 0 turns to starboard).
  Real plane_sign = -1;

  /// InputError naming the option unless deflection, switch angle > 0,
  /// the start finite and the sign ±1.
  void validate() const;
};

/// Sampled once per time step with the controlled angle (pitch, or heading
/// change since the start), like an autopilot: the first command turns the
/// angle positive; each time the angle reaches the switch angle in the
/// direction it is being turned, the command reverses.
class ZigZagRule {
 public:
  /// Validates `options` (InputError).
  explicit ZigZagRule(const ZigZagOptions& options);
  /// The plane command at `time` for the measured `angle`; before the start
  /// the rule is idle and returns NaN (the channel keeps its schedule).
  Real update(Real time, Real angle);
  /// Times at which the command reversed [s].
  const std::vector<Real>& switch_times() const { return m_switch_times; }
  /// The options in use.
  const ZigZagOptions& options() const { return m_options; }

  /// Writes the direction being turned and the reversals so far.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote.
  void read_checkpoint(BinaryReader& in);

 private:
  ZigZagOptions m_options;
  Real m_direction = 1;  // +1 while turning the angle positive
  std::vector<Real> m_switch_times;
};

}  // namespace oversea
