#pragma once
// Hydrodynamic loads from nondimensional coefficients: the standard submarine
// equations of Gertler & Hagen (1967) as revised by Feldman (1979), the
// subset that the SUBOFF captive-model data (reference/suboff_coefficients.csv)
// and the usual estimates fill. The seed's fast mode (ch. 5.2, Watt's model).

#include <map>
#include <string>
#include <vector>

#include "bodies/BodyState.hpp"
#include "bodies/FlowAngles.hpp"
#include "bodies/HydrodynamicDerivatives.hpp"
#include "bodies/LoadFunction.hpp"

namespace oversea {

/// Water, reference length and coefficients of the model.
struct CoefficientHydrodynamicsOptions {
  Real density = 1025;  ///< ρ [kg/m³]
  Real length = 0;      ///< L the coefficients are made nondimensional with [m]
  /// Coefficient name → value (prime system on L and the speed, per radian);
  /// names as in coefficient_names(), absent ones are zero.
  std::map<std::string, Real> coefficients;

  /// InputError unless ρ, L > 0 and every name is known (the message lists
  /// the valid ones) with a finite value.
  void validate() const;
};

/// Quasi-steady coefficient model of the hull with undeflected appendages
/// (controls and propeller are separate: ControlSurfaceLoads, Propeller).
///
/// Each term is ½ρ L^k C' a b, with a, b from u, v, w, p, q, r, their rates,
/// |u| and the cross-flow speed c = √(v² + w²); k = 2 + (1 per p, q, r or
/// u̇, v̇, ẇ factor) + (2 per ṗ, q̇, ṙ factor) + (1 for K, M, N): the prime
/// system F' = F/(½ρL²U²), M' = M/(½ρL³U²) with s' = sL/U, ṡ' = ṡL/U² etc.
/// Terms (Feldman's names, written X_uu for X'_u|u| and Y_v|v| for his
/// Y'_v|(v²+w²)^½|):
///   X: X_udot u̇, X_uu u|u|, X_vv v², X_ww w², X_qq q², X_rr r², X_vr vr, X_wq wq
///   Y: Y_vdot v̇, Y_pdot ṗ, Y_rdot ṙ, Y_star u², Y_v uv, Y_p up, Y_r ur, Y_v|v| vc
///   Z: Z_wdot ẇ, Z_qdot q̇, Z_star u², Z_w uw, Z_q uq, Z_w|w| wc
///   K: K_vdot v̇, K_pdot ṗ, K_rdot ṙ, K_star u², K_v uv, K_p up, K_r ur
///   M: M_wdot ẇ, M_qdot q̇, M_star u², M_w uw, M_q uq, M_w|w| wc
///   N: N_vdot v̇, N_pdot ṗ, N_rdot ṙ, N_v uv, N_p up, N_r ur, N_v|v| vc
/// Not included: Feldman's higher-order and coupling terms (X_vvη, Z_|q|δs,
/// M_|w|q, the η = u_c/u propeller terms, …) — none has a public SUBOFF value.
/// Velocity terms scale with the body speed u (not the total speed), as in
/// Gertler–Hagen: nothing at u = 0 except the cross-flow and X terms.
class CoefficientHydrodynamics {
 public:
  /// Validates `options` (InputError).
  explicit CoefficientHydrodynamics(const CoefficientHydrodynamicsOptions& options);

  /// F_H = [X Y Z K M N] [N, N m] in body axes about the body origin, from
  /// the state's velocity and acceleration (added mass: the load depends on
  /// ṡ, so the integrator's equations are implicit, seed 2.3).
  Vec6 load(const BodyState& state) const;
  /// The velocity-dependent part only (no acceleration terms).
  Vec6 velocity_load(const Vec6& velocity) const;
  /// The load as a LoadFunction (copies the model).
  LoadFunction load_function() const;
  /// Added mass M_A = −∂F_H/∂ṡ (constant) and damping D = ∂F_H/∂s at
  /// `velocity` (the exact Jacobian of velocity_load; at straight-ahead
  /// motion u = U its linear entries are ½ρL^k C' U, e.g. D(2,2) = ½ρL²Z'_w U).
  HydrodynamicDerivatives derivatives(const Vec6& velocity) const;
  /// Hydrodynamic roll stability derivative ∂K'/∂Φ at Φ = 0 (seed 5.2) for
  /// steady translation at incidence Θ `incidence` [rad]: the change of
  /// K' = K/(½ρL³U²) with the cross-flow's orientation (FlowAngles), per
  /// rad, at no rotation. Positive destabilises a rising boat (its roll turns
  /// the cross-flow so the sail's lift rolls it further); with the terms here
  /// it is −K'_v sin Θ cos Θ plus the cross-flow term's share.
  Real roll_orientation_derivative(Real incidence) const;
  /// −∂F_H/∂ṡ [kg, kg m, kg m²].
  const Mat6& added_mass() const { return m_added_mass; }
  /// Value of coefficient `name` (0 if absent; InputError if unknown).
  Real coefficient(const std::string& name) const;
  /// The options in use.
  const CoefficientHydrodynamicsOptions& options() const { return m_options; }

 private:
  struct Term {
    int row;
    int a, b;    // variable indices; b < 0 for single-factor (acceleration) terms
    Real scale;  // ½ρL^k C'
  };
  std::vector<Term> m_terms;  // velocity terms with non-zero coefficients
  Mat6 m_added_mass = Mat6::Zero();
  CoefficientHydrodynamicsOptions m_options;
};

/// Valid coefficient names, in the order of the table above.
std::vector<std::string> coefficient_names();

/// `coefficients` with the horizontal-plane terms a body of revolution
/// mirrors from the vertical plane filled in where absent (a 90° turn about x
/// takes w → v, q → −r, Z → Y, M → −N): Y_v = Z_w, Y_r = −Z_q, Y_vdot = Z_wdot,
/// Y_rdot = −Z_qdot, Y_v|v| = Z_w|w|, N_v = −M_w, N_r = M_q, N_vdot = −M_wdot,
/// N_rdot = M_qdot, N_v|v| = −M_w|w|, X_vv = X_ww, X_rr = X_qq, X_vr = −X_wq.
/// Estimates: appendages (the sail) break the symmetry (REFERENCES.md §3).
std::map<std::string, Real> with_mirrored_horizontal_plane(
    std::map<std::string, Real> coefficients);

}  // namespace oversea
