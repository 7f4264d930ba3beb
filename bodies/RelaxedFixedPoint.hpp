#pragma once
// Relaxed fixed-point corrector ẏ ← (1−γ)ẏ + γF(ẏ) (seed 3.8).

#include "bodies/CorrectorMethod.hpp"

namespace oversea {

/// Options of the relaxed fixed point.
struct RelaxedFixedPointOptions {
  /// γ from iteration `ramp_iterations` on; 1 is plain fixed point, which
  /// diverges when |added mass / mass| > 1 in any DOF (seed appendix B).
  Real relaxation = 0.5;
  /// γ of the first corrector, raised linearly to `relaxation` (the seed used
  /// a smaller γ while the first loads are poorly converged).
  Real initial_relaxation = 0.5;
  /// Correctors over which γ ramps from `initial_relaxation` (0: no ramp).
  int ramp_iterations = 0;
  /// Whether the seven kinematic rows (position and quaternion rates) are
  /// relaxed too, as 3.8 is written. Off by default: their map has a
  /// Lipschitz constant O(Δt) and needs no relaxation (relaxing them caps the
  /// convergence factor at 1 − γ whatever the added mass), so they are set
  /// from the just-updated velocities instead (block Gauss–Seidel).
  bool relax_kinematics = false;
  /// InputError unless 0 < γ ≤ 1 for both and ramp_iterations ≥ 0.
  void validate() const;
};

/// Relaxed fixed point. Converges linearly at best, so needs more correctors
/// than Newton (seed: 10), but needs no Jacobian.
class RelaxedFixedPoint : public CorrectorMethod {
 public:
  /// Validates `options`.
  explicit RelaxedFixedPoint(const RelaxedFixedPointOptions& options);
  Vec13 next_rate(const StepEquations& equations, const Vec13& rate, const Vec6& load,
                  int iteration) const override;
  std::string name() const override { return "relaxed-fixed-point"; }
  /// γ used at corrector `iteration` (0-based).
  Real relaxation(int iteration) const;

 private:
  RelaxedFixedPointOptions m_options;
};

}  // namespace oversea
