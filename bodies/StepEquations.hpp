#pragma once
// The interface between a corrector and the physics (STYLE.md §7): the
// implicit equations A ẏ = g(t, y, ẏ) of one body at one time level, with y
// tied to ẏ by the integration formula, so they are equations in ẏ alone
// (seed 3.4). Loads enter as numbers evaluated at the current iterate; where
// they came from (CFD, coefficients) is invisible here.

#include "bodies/BodyTypes.hpp"
#include "bodies/HydrodynamicDerivatives.hpp"

namespace oversea {

/// Equations of one time level, as seen by a corrector.
class StepEquations {
 public:
  virtual ~StepEquations() = default;
  /// Imbalance g − A ẏ at the rates `rate`, with `load` the hydrodynamic load
  /// evaluated at that iterate (seed 3.11, sign of 3.12's right-hand side).
  virtual Vec13 residual(const Vec13& rate, const Vec6& load) const = 0;
  /// Fixed-point map F(ẏ) = A⁻¹ g (seed 3.5) with `load` evaluated at ẏ.
  virtual Vec13 fixed_point_map(const Vec13& rate, const Vec6& load) const = 0;
  /// Approximate J = ∂(A ẏ − g)/∂ẏ (seed 3.12), including the dependence of y
  /// on ẏ through the integration formula; the hydrodynamic part comes from
  /// `load_derivatives`, the rest is exact.
  virtual Mat13 approximate_jacobian(const Vec13& rate,
                                     const HydrodynamicDerivatives& load_derivatives) const = 0;
};

}  // namespace oversea
