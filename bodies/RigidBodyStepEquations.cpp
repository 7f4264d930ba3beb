#include "bodies/RigidBodyStepEquations.hpp"

#include <algorithm>
#include <cmath>

#include "bodies/BodyState.hpp"
#include "bodies/RigidBodyEquations.hpp"

namespace oversea {

RigidBodyStepEquations::RigidBodyStepEquations(const MassProperties& properties,
                                               const DofMask& mask, const Vec13& history, Real beta)
    : m_properties(properties),
      m_mass_matrix(rigid_body_mass_matrix(properties)),
      m_mask(mask),
      m_history(history),
      m_beta(beta) {}

Eigen::Matrix<Real, 7, 1> RigidBodyStepEquations::kinematics(const Vec13& y) const {
  const Eigen::Quaterniond q = attitude_of(y);
  const Vec6 s = y.head<6>();
  Eigen::Matrix<Real, 7, 1> k;
  k.head<3>() = position_rate(q, s);
  k.tail<4>() = quaternion_rate(q, s.tail<3>());
  return k;
}

Vec13 RigidBodyStepEquations::residual(const Vec13& rate, const Vec6& load) const {
  const Vec13 y = state_of(rate);
  const Vec6 sdot = rate.head<6>();
  Vec13 r;
  r.head<6>() = equation_imbalance(m_properties, y.head<6>(), sdot, attitude_of(y), load);
  // A fixed DOF's equation is the constraint ṡ_k = 0.
  for (int i = 0; i < 6; ++i)
    if (!m_mask.is_free(i))
      r(i) = -sdot(i);
  r.tail<7>() = kinematics(y) - rate.tail<7>();
  return r;
}

Vec13 RigidBodyStepEquations::fixed_point_map(const Vec13& rate, const Vec6& load) const {
  const Vec13 y = state_of(rate);
  Vec13 f;
  f.head<6>() = rigid_body_acceleration(m_mass_matrix, m_properties, y.head<6>(), attitude_of(y),
                                        load, m_mask);
  f.tail<7>() = kinematics(y);
  return f;
}

Mat13 RigidBodyStepEquations::approximate_jacobian(
    const Vec13& rate, const HydrodynamicDerivatives& load_derivatives) const {
  // Rigid-body part (mass matrix, coupling b, hydrostatics, kinematics) by
  // central differences of the residual without hydrodynamic load: exact to
  // ~1e-9 and far cheaper than one flow iteration. Hydrodynamic part from the
  // estimate: −∂F_H/∂ẏ = M_A − β D on the dynamic rows.
  Mat13 j;
  const Vec6 no_load = Vec6::Zero();
  for (int k = 0; k < 13; ++k) {
    const Real h = 1e-6 * std::max<Real>(1, std::abs(rate(k)));
    Vec13 plus = rate, minus = rate;
    plus(k) += h;
    minus(k) -= h;
    j.col(k) = -(residual(plus, no_load) - residual(minus, no_load)) / (2 * h);
  }
  const Mat6 hydro = load_derivatives.added_mass - m_beta * load_derivatives.damping;
  for (int i = 0; i < 6; ++i)
    if (m_mask.is_free(i))
      j.block<1, 6>(i, 0) += hydro.row(i);
  return j;
}

}  // namespace oversea
