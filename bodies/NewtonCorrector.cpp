#include "bodies/NewtonCorrector.hpp"

#include <Eigen/LU>

namespace oversea {

Vec13 NewtonCorrector::next_rate(const StepEquations& equations, const Vec13& rate,
                                 const Vec6& load, int /*iteration*/) const {
  // Rebuilt every iteration: it is cheap, and the rigid-body part follows the
  // state (seed: all but the static derivatives updated each corrector).
  const Mat13 j = equations.approximate_jacobian(rate, m_derivatives);
  return rate + j.partialPivLu().solve(equations.residual(rate, load));
}

}  // namespace oversea
