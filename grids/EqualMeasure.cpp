#include "grids/EqualMeasure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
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

std::vector<Real> stations_by_turning(Real start, Real length, Index n, Real weight, Real grading,
                                      const std::function<std::pair<Real, Real>(Real)>& slopes) {
  constexpr Real pi = std::numbers::pi;
  constexpr int samples = 8192;
  std::vector<Real> x(samples + 1), m(samples + 1);
  for (int q = 0; q <= samples; ++q) {
    x[q] = start + length * end_graded(static_cast<Real>(q) / samples, grading);
    Real turned = 0;
    if (q == samples) {
      turned = 2 * pi;
    } else if (q > 0) {
      const auto [first, second] = slopes(x[q]);
      // The normal angle atan2(1, −f') runs from π (slope +∞) to 0 (−∞).
      turned = (pi - std::atan2(1.0, -first)) + (pi - std::atan2(1.0, -second));
    }
    m[q] = weight * turned / (2 * pi) + (1 - weight) * (x[q] - start) / length;
    if (q > 0)
      m[q] = std::max(m[q], m[q - 1]);  // round-off in the angles
  }
  return equal_measure(x, m, n);
}

}  // namespace oversea
