#pragma once
// A motion given in advance: the body's state as a function of time.

#include "bodies/BodyState.hpp"

namespace oversea {

/// Interface of prescribed motions. state_at() returns position, attitude,
/// body-axis velocity and acceleration, mutually consistent (the velocity is
/// the derivative of the pose), so grids move and the flow sees the same motion.
class PrescribedMotion {
 public:
  virtual ~PrescribedMotion() = default;
  /// State at `time` [s].
  virtual BodyState state_at(Real time) const = 0;
};

}  // namespace oversea
