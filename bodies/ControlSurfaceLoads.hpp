#pragma once
// Loads of deflected control surfaces (seed appendix A.1, eqs A.1–A.3; Watt's
// semi-empirical model): lift linear in the deflection up to a stall angle,
// drag quadratic. They are added to the loads of the hull with undeflected
// appendages (CFD or coefficients), which linearised foil theory allows while
// the planes are not stalled.

#include <numbers>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Deflections of the control surfaces [rad]. Signs follow the coefficients'
/// convention (SUBOFF: M'_δs < 0, so δs > 0 pitches the bow down).
struct ControlDeflections {
  Real stern_planes = 0;  ///< δs
  Real rudder = 0;        ///< δr
  Real bow_planes = 0;    ///< δb (fore or sail planes; zero coefficients if none)
};

/// Nondimensional control coefficients (Gertler–Hagen prime system on L) and
/// limits of the control surfaces.
struct ControlSurfaceOptions {
  Real density = 1025;       ///< ρ [kg/m³]
  Real length = 0;           ///< L, the length the coefficients are made nondimensional with [m]
  Real Z_deltas = 0;         ///< Z'_δs: Z = ½ρL² Z'_δs u² δs (A.1)
  Real M_deltas = 0;         ///< M'_δs: M = ½ρL³ M'_δs u² δs (A.2)
  Real Y_deltar = 0;         ///< Y'_δr: Y = ½ρL² Y'_δr u² δr
  Real N_deltar = 0;         ///< N'_δr: N = ½ρL³ N'_δr u² δr
  Real Z_deltab = 0;         ///< Z'_δb of the bow planes
  Real M_deltab = 0;         ///< M'_δb of the bow planes
  Real X_deltas_deltas = 0;  ///< X'_δsδs: X = ½ρL² X'_δsδs u² δs² (A.3, ≤ 0)
  Real X_deltar_deltar = 0;  ///< X'_δrδr (A.3, ≤ 0)
  Real X_deltab_deltab = 0;  ///< X'_δbδb (≤ 0)
  /// Largest |deflection| of each surface [rad]; commands beyond are clipped.
  Real stern_plane_limit = std::numbers::pi / 6;  // 30°
  Real rudder_limit = std::numbers::pi / 6;
  Real bow_plane_limit = std::numbers::pi / 6;
  /// |δ| beyond which the lift (Y, Z, M, N) stops growing [rad] (see
  /// ControlSurfaceLoads); default: no stall within the deflection limits.
  Real stall_angle = std::numbers::pi / 6;

  /// InputError naming the option unless ρ, L > 0, every coefficient is
  /// finite, the drag coefficients are ≤ 0 and the limits and stall angle
  /// are in (0, π/2].
  void validate() const;
};

/// Loads of the control surfaces in body axes about the body origin.
///
/// Stall model: below the stall angle the lift is linear in δ (A.1, A.2);
/// beyond it the lift is held at its value at the stall angle (a plateau, the
/// simplest model with no post-stall data: real foils lose part of their lift,
/// so this over-predicts control authority there). The drag (A.3) keeps
/// growing as δ², which post-stall is closer to the truth than the lift.
/// Deflections are first clipped to the surface's limit. Lift scales with u²
/// as A.1–A.3 are written (ahead motion; astern, u < 0, is not modelled).
/// A '+' tail deflected symmetrically gives no roll moment (K = 0).
class ControlSurfaceLoads {
 public:
  /// Validates `options` (InputError).
  explicit ControlSurfaceLoads(const ControlSurfaceOptions& options);
  /// [X Y Z K M N] [N, N m] at body velocity `velocity` = [u v w p q r].
  Vec6 load(const Vec6& velocity, const ControlDeflections& deflections) const;
  /// `deflections` clipped to the limits.
  ControlDeflections clipped(const ControlDeflections& deflections) const;
  /// The options in use.
  const ControlSurfaceOptions& options() const { return m_options; }

 private:
  ControlSurfaceOptions m_options;
};

}  // namespace oversea
