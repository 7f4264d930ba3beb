#pragma once
// One corrector iteration of the implicit step equations (seed ch. 3.1.3):
// from the current rates ẏ[j] and the load evaluated there, the next ẏ[j+1].

#include <string>

#include "bodies/StepEquations.hpp"

namespace oversea {

/// A way to solve the step equations iteratively, one load evaluation per
/// iteration. Stateless between steps; selected per body by name.
class CorrectorMethod {
 public:
  virtual ~CorrectorMethod() = default;
  /// ẏ[j+1] from ẏ[j] (`rate`) and the hydrodynamic load at ẏ[j]; `iteration`
  /// is j (0 for the first corrector of a step).
  virtual Vec13 next_rate(const StepEquations& equations, const Vec13& rate, const Vec6& load,
                          int iteration) const = 0;
  /// Name as chosen in options ("newton", "relaxed-fixed-point").
  virtual std::string name() const = 0;
};

}  // namespace oversea
