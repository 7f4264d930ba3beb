#pragma once
// Motion at constant body-axis velocity: straight line, or a steady turn
// (circle, helix) when the angular velocity is non-zero.

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// Constant s = [u v w p q r] in body axes from a pose at `start_time`
/// (also extrapolated before it). Exact: q(t) = q0 ⊗ exp(½ω(t − t0)) and the
/// position integrates R(t) v in closed form.
class ConstantVelocityMotion : public PrescribedMotion {
 public:
  /// From `start` (position, attitude, velocity; its acceleration is ignored)
  /// at `start_time` [s]. InputError if not finite.
  ConstantVelocityMotion(Real start_time, const BodyState& start);
  BodyState state_at(Real time) const override;

 private:
  Real m_start_time;
  BodyState m_start;
};

}  // namespace oversea
