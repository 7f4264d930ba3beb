#include "grids/EqualMeasure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oversea {

Real end_graded(Real t, Real a) {
  const Real u = std::pow(t, a), v = std::pow(1 - t, a);
  return u / (u + v);
}

std::vector<Real> invert_measure(const std::vector<Real>& tau, const std::vector<Real>& m,
                                 const std::vector<Real>& targets) {
  if (tau.size() != m.size() || tau.size() < 2)
    throw std::logic_error("invert_measure: needs two or more samples");
  std::vector<Real> out(targets.size());
  std::size_t q = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Real target = targets[k];
    if (target <= 0) {
      out[k] = tau.front();
      continue;
    }
    if (target >= 1) {
      out[k] = tau.back();
      continue;
    }
    while (q + 2 < m.size() && m[q + 1] < target)
      ++q;
    const Real span = m[q + 1] - m[q];
    const Real w = span > 0 ? std::clamp((target - m[q]) / span, 0.0, 1.0) : 0.0;
    out[k] = tau[q] + w * (tau[q + 1] - tau[q]);
  }
  return out;
}

std::vector<Real> equal_measure(const std::vector<Real>& tau, const std::vector<Real>& m, Index n) {
  if (n < 1)
    throw std::logic_error("equal_measure: n must be at least 1");
  std::vector<Real> targets(static_cast<std::size_t>(n + 1));
  for (Index k = 0; k <= n; ++k)
    targets[k] = static_cast<Real>(k) / static_cast<Real>(n);
  return invert_measure(tau, m, targets);
}

}  // namespace oversea
