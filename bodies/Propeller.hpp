#pragma once
// Propeller thrust and torque with Watt's high-incidence wake model (seed
// appendix A.2, eqs A.4–A.8).

#include <limits>
#include <vector>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Propeller particulars and model constants. The defaults of the wake model
/// are the seed's experimentally determined values (A.6–A.8); the open-water
/// polynomials have no default: they change every answer (STYLE.md §8).
struct PropellerOptions {
  Real density = 1025;  ///< ρ [kg/m³]
  Real diameter = 0;    ///< D [m]
  /// K_T(J) = Σ_i thrust_coefficients[i] J^i (the seed: 8th order, from Watt).
  std::vector<Real> thrust_coefficients;
  /// K_Q(J) = Σ_i torque_coefficients[i] J^i.
  std::vector<Real> torque_coefficients;
  Real thrust_deduction_factor = 0.8662;  ///< 1 − t
  Real wake_fraction = 0.31;              ///< w_T0, Taylor wake fraction at Θ = 0
  Real wake_decay = 3.4;                  ///< k of e^{−(kΘ)^γ} [1/rad]
  Real wake_exponent = 1.18;              ///< γ
  /// J_bs: advance ratio at self-propulsion (A.8); the seed's hull at full
  /// scale: 1.100 (0.9822 at model scale). See self_propulsion_advance_ratio().
  Real self_propulsion_advance_ratio = 1.100;
  /// Largest J at which K_T, K_Q are evaluated: J_m is clipped to
  /// [0, max_advance_ratio] first, because polynomial fits diverge outside
  /// their data (an 8th-order fit at the J ≫ 1 of a nearly stopped propeller,
  /// or J < 0 astern, which this model does not cover). Set it to the end of
  /// the fit's range; default: no upper clip.
  Real max_advance_ratio = std::numeric_limits<Real>::infinity();

  /// InputError naming the option unless ρ, D, 1 − t, k, γ, J_bs, J_max > 0,
  /// 0 ≤ w_T0 < 1 and both polynomials are non-empty and finite.
  void validate() const;
};

/// Thrust X_P and torque reaction K_P on the hull, in body axes.
///
/// The propeller turns at n = u_c / (J_bs D) (A.8), set by the commanded
/// speed u_c, and sees the modified advance ratio
///   J_m = u (1 − w_T0 e^{−(kΘ)^γ}) / (n D (1 − w_T0)),  Θ = atan(√(v²+w²)/u)
/// (A.6, A.7). The printed A.6 lost the exponent's minus sign; with it the
/// hull wake fades as the incidence grows: J_m = u/(nD) at Θ = 0 and rises to
/// u/(nD(1 − w_T0)) at large Θ (PHYSICS.md). So at u = u_c and Θ = 0, J_m =
/// J_bs: self-propulsion. The pitch rate q is not in the wake model (Watt's
/// wind-tunnel data had no rotation).
class Propeller {
 public:
  /// Validates `options` (InputError).
  explicit Propeller(const PropellerOptions& options);

  /// Revolutions n [1/s] for commanded speed `commanded_speed` [m/s] (A.8).
  Real revolutions(Real commanded_speed) const;
  /// Flow incidence Θ [rad] of body velocity [u v w …] (A.7); atan2, so
  /// u ≤ 0 gives Θ ≥ π/2 instead of a sign flip.
  static Real incidence(const Vec6& velocity);
  /// J_m at `velocity` and `revolutions` n > 0 (A.6).
  Real advance_ratio(const Vec6& velocity, Real revolutions) const;
  /// K_T(J).
  Real thrust_coefficient(Real advance_ratio) const;
  /// K_Q(J).
  Real torque_coefficient(Real advance_ratio) const;
  /// [X_P 0 0 K_P 0 0] [N, N m]: X_P = ρn²D⁴(1−t)K_T(J_m) (A.4) and
  /// K_P = −ρn²D⁵K_Q(J_m) (A.5), J_m clipped to [0, max_advance_ratio].
  /// Zero if u_c = 0 (propeller stopped).
  Vec6 load(const Vec6& velocity, Real commanded_speed) const;

  /// The J that makes the thrust at u = `speed`, Θ = 0 equal `resistance` [N]:
  /// the root of ρ(u/(JD))²D⁴(1−t)K_T(J) = R, searched on (0, J_max] where
  /// J_max is the first zero of K_T (or 10). For a resistance ∝ u² it does not
  /// depend on the speed, which is why A.8 can fix n ∝ u_c. NumericalError if
  /// there is no root. `options.self_propulsion_advance_ratio` is ignored.
  static Real self_propulsion_advance_ratio(const PropellerOptions& options, Real resistance,
                                            Real speed);
  /// The options in use.
  const PropellerOptions& options() const { return m_options; }

 private:
  PropellerOptions m_options;
};

}  // namespace oversea
