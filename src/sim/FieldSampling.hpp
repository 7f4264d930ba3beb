#pragma once
// Point values of the flow solution for comparisons with published data: the
// nearest owned cell's linear reconstruction φ_c + ∇φ_c·(x − x_c), taken from
// whichever rank holds the nearest cell, so every rank gets the same number.
// On overset grids the nearest field cell (never a hole or receptor).

#include <array>
#include <vector>

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// Samples the velocity of a solver at points. Gradients are computed once at
/// construction (least squares), so build it after the solution is final.
class VelocitySampler {
 public:
  VelocitySampler(const PimpleSolver& solver, const Communicator& comm);
  /// Velocity at x (collective: every rank must call with the same x).
  Vec3 operator()(const Vec3& x) const;

 private:
  const PimpleSolver& m_solver;
  const Communicator& m_comm;
  std::array<std::vector<Vec3>, 3> m_gradients;
};

}  // namespace oversea
