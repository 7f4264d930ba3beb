#pragma once
// The 13 equations of a free rigid body at one time level: dynamics (2.1) on
// the free DOFs, ṡ = 0 on the fixed ones, position and quaternion kinematics,
// with y = y_hist + β ẏ (BDF1 or BDF2, seed 3.3).

#include "bodies/DofMask.hpp"
#include "bodies/MassProperties.hpp"
#include "bodies/StepEquations.hpp"

namespace oversea {

/// Rigid-body equations at one time level. Cheap to build (no allocation):
/// the integrator makes one per step. References nothing after construction.
class RigidBodyStepEquations : public StepEquations {
 public:
  /// `history` is the known part of the integration formula and `beta` the
  /// factor of ẏ: y = history + beta ẏ. `properties` are at the new time level.
  RigidBodyStepEquations(const MassProperties& properties, const DofMask& mask,
                         const Vec13& history, Real beta);

  /// y of the rates: history + β ẏ (quaternion part not normalised).
  Vec13 state_of(const Vec13& rate) const { return m_history + m_beta * rate; }

  Vec13 residual(const Vec13& rate, const Vec6& load) const override;
  Vec13 fixed_point_map(const Vec13& rate, const Vec6& load) const override;
  Mat13 approximate_jacobian(const Vec13& rate,
                             const HydrodynamicDerivatives& load_derivatives) const override;

 private:
  /// Kinematic rates [ẋ0 ẏ0 ż0, q̇] at state y.
  Eigen::Matrix<Real, 7, 1> kinematics(const Vec13& y) const;

  MassProperties m_properties;
  Mat6 m_mass_matrix;
  DofMask m_mask;
  Vec13 m_history;
  Real m_beta;
};

}  // namespace oversea
