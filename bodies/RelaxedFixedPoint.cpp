#include "bodies/RelaxedFixedPoint.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"

namespace oversea {

void RelaxedFixedPointOptions::validate() const {
  require_input(
      std::isfinite(relaxation) && relaxation > 0 && relaxation <= 1,
      "relaxed fixed point: relaxation γ must be in (0, 1], got " + std::to_string(relaxation));
  require_input(
      std::isfinite(initial_relaxation) && initial_relaxation > 0 && initial_relaxation <= 1,
      "relaxed fixed point: initial relaxation must be in (0, 1], got " +
          std::to_string(initial_relaxation));
  require_input(ramp_iterations >= 0, "relaxed fixed point: ramp iterations must be >= 0, got " +
                                          std::to_string(ramp_iterations));
}

RelaxedFixedPoint::RelaxedFixedPoint(const RelaxedFixedPointOptions& options) : m_options(options) {
  m_options.validate();
}

Real RelaxedFixedPoint::relaxation(int iteration) const {
  if (iteration >= m_options.ramp_iterations)
    return m_options.relaxation;
  const Real f = static_cast<Real>(iteration) / m_options.ramp_iterations;
  return m_options.initial_relaxation + f * (m_options.relaxation - m_options.initial_relaxation);
}

Vec13 RelaxedFixedPoint::next_rate(const StepEquations& equations, const Vec13& rate,
                                   const Vec6& load, int iteration) const {
  const Real gamma = relaxation(iteration);
  const Vec13 f = equations.fixed_point_map(rate, load);
  Vec13 next = (1 - gamma) * rate + gamma * f;
  if (!m_options.relax_kinematics) {
    // Block Gauss–Seidel: kinematic rates from the velocities just updated,
    // so the position moves in the same iteration as the velocity (else the
    // first position increment is zero and looks converged).
    Vec13 updated = rate;
    updated.head<6>() = next.head<6>();
    next.tail<7>() = equations.fixed_point_map(updated, load).tail<7>();
  }
  return next;
}

}  // namespace oversea
