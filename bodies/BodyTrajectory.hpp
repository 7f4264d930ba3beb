#pragma once
// The motion of a free body as far as it is known: the states of the time
// levels accepted so far and the iterate of the step in progress. Grids
// attached to the body move with it through the same interface as grids
// with a prescribed motion (sim/GridMotion), so the time loop moves,
// re-assembles and gives wall velocities alike for both.

#include <vector>

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// Recorded states of one body; state_at() answers only at recorded times.
class BodyTrajectory : public PrescribedMotion {
 public:
  /// Starts with `state` at `time`.
  BodyTrajectory(Real time, const BodyState& state);
  /// The current iterate of the step to `time` (after the last level);
  /// replaces any earlier iterate.
  void set_iterate(Real time, const BodyState& state);
  /// Makes the iterate a time level.
  void accept_iterate();
  /// Continues from `state` at `time` (a restart): keeps the first level,
  /// where displacements are measured from, and drops every other level
  /// and any iterate. std::logic_error unless `time` is after the first.
  void resume(Real time, const BodyState& state);
  /// State at a level's time or the iterate's (to 1e-9 relative);
  /// std::out_of_range for any other time: a free body's future is unknown.
  BodyState state_at(Real time) const override;
  /// The last accepted level.
  const BodyState& last() const { return m_states.back(); }

 private:
  std::vector<Real> m_times;
  std::vector<BodyState> m_states;
  bool m_has_iterate = false;
  Real m_iterate_time = 0;
  BodyState m_iterate;
};

}  // namespace oversea
