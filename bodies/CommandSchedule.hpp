#pragma once
// Time-tagged set-points of one command channel (the seed's Table 5.1:
// sternplane angle, commanded speed), held until the next tag.

#include <vector>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// One set-point: `value` from `time` on.
struct CommandTag {
  Real time = 0;   ///< [s]
  Real value = 0;  ///< in the channel's unit (rad, m/s, m)
};

/// Piecewise-constant command: the value of the last tag at or before t
/// (a tag applies from its own time on), `initial` before the first tag.
class CommandSchedule {
 public:
  /// Always `initial`.
  explicit CommandSchedule(Real initial = 0) : m_initial(initial) {}
  /// InputError unless the tags are finite with strictly increasing times.
  CommandSchedule(Real initial, std::vector<CommandTag> tags);

  /// Appends a tag after the last one (InputError otherwise).
  void add(Real time, Real value);
  /// Value at `time`.
  Real value_at(Real time) const;
  /// Time of the last tag at or before `time` (−∞ if none).
  Real last_change(Real time) const;
  /// Time of the first tag after `time` (+∞ if none): where a driver must
  /// end a step so a command is not smeared over it.
  Real next_change(Real time) const;
  /// The tags.
  const std::vector<CommandTag>& tags() const { return m_tags; }

 private:
  Real m_initial;
  std::vector<CommandTag> m_tags;
};

}  // namespace oversea
