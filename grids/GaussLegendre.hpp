#pragma once
// 8-point Gauss–Legendre quadrature on one interval: exact for polynomials of
// degree 15, which the hull and appendage forms use on panels where their
// integrands are smooth (after a substitution at a pole).

#include <array>

#include "core/Types.hpp"

namespace oversea {

/// ∫_a^b f(x) dx by 8-point Gauss–Legendre.
template <class F>
Real gauss_legendre_8(F&& f, Real a, Real b) {
  static constexpr std::array<Real, 4> node = {0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<Real, 4> weight = {0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};
  const Real mid = 0.5 * (a + b), half = 0.5 * (b - a);
  Real sum = 0;
  for (std::size_t q = 0; q < node.size(); ++q) {
    for (Real side : {-1.0, 1.0})
      sum += weight[q] * f(mid + side * half * node[q]);
  }
  return half * sum;
}

}  // namespace oversea
