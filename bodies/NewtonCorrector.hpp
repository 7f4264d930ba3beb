#pragma once
// Newton corrector with an approximate Jacobian (seed 3.10–3.12).

#include "bodies/CorrectorMethod.hpp"

namespace oversea {

/// ẏ[j+1] = ẏ[j] + J⁻¹ (g − A ẏ[j]) with J from the step equations and an
/// estimate of the hydrodynamic derivatives. The estimate changes the
/// convergence rate, never the converged answer; the seed converged with
/// errors of −50 %…+100 % in it.
class NewtonCorrector : public CorrectorMethod {
 public:
  /// Uses `load_derivatives` for the hydrodynamic part of J.
  explicit NewtonCorrector(const HydrodynamicDerivatives& load_derivatives)
      : m_derivatives(load_derivatives) {}
  Vec13 next_rate(const StepEquations& equations, const Vec13& rate, const Vec6& load,
                  int iteration) const override;
  std::string name() const override { return "newton"; }
  /// Replaces the estimate (e.g. a coefficient model's, updated per step).
  void set_load_derivatives(const HydrodynamicDerivatives& d) { m_derivatives = d; }
  /// The current estimate.
  const HydrodynamicDerivatives& load_derivatives() const { return m_derivatives; }

 private:
  HydrodynamicDerivatives m_derivatives;
};

}  // namespace oversea
