#pragma once
// A parametric full-form ship hull below its waterline: the study's tanker
// (shared/PHYSICS.md, "Geometry": SSPA720 scaled to L = 300 m, draught 17.9 m,
// 161 000 t; its offsets are not available). In the hull's own frame x runs
// from the bow pole (x = 0) aft to the stern pole (x = L), z down from the
// waterline (z = 0) to the keel (z = T), y across. Sections are half
// superellipses
//
//   |y / b(x)|^n + (z / d(x))^n = 1,   0 ≤ z ≤ d(x),
//
// n the section exponent (2 elliptic; larger is a box with a rounder bilge),
// with half-breadth b = B/2 · g(x) and depth d = T · h(x), and an exponent
// n(x) = 2 + (n_M − 2) · g · h that is n_M on the midbody and falls to 2
// (elliptic) toward the poles, as real sections turn from U to V toward the
// ends; a pole fan of boxy sections would give folded-looking cells. Both are 1 on the
// parallel midbody and fall to zero at the bow and stern poles along
// superellipse quadrants (1 − u^p)^(1/p): b over the whole entrance (run),
// u from 0 where the midbody ends to 1 at the pole, so p shapes the waterline
// in plan (2 elliptic, larger fuller); d only over the last part of it, the
// forefoot (the stern's rising buttock), with the same exponent. So the body
// closes at two points on the waterline as a polar O-grid wants, with
// sections of bounded aspect ratio near them (a different exponent in
// profile would make them slivers), and the midbody length is solved from
// the block coefficient.

#include <string>

#include "core/Types.hpp"

namespace oversea {

/// The form's parameters; the names are the case keys of
/// `generator: {type: ship-hull, hull: {...}}`. Lengths in metres.
struct ShipHullFormOptions {
  /// Length L from bow pole to stern pole [m].
  Real length = 300.0;
  /// Beam B at the waterline on the midbody [m]; 0 solves it from
  /// `displacement` (with `density`) and the block coefficient.
  Real beam = 0.0;
  /// Draught T, waterline to keel [m].
  Real draught = 17.9;
  /// Displaced mass [t] when `beam` is 0; the study's tanker displaces 161 000 t.
  Real displacement = 161000.0;
  /// Water density for `displacement` [kg/m³].
  Real density = 1025.0;
  /// Block coefficient C_B = V / (L B T) [-].
  Real block_coefficient = 0.80;
  /// Section exponent n_M ≥ 2 on the midbody [-]; the midship section
  /// coefficient follows, C_M = Γ(1 + 1/n)² / Γ(1 + 2/n) (0.785 for 2, 0.977
  /// for 8).
  Real section_exponent = 8.0;
  /// Share of the non-parallel length at the bow (the entrance), the rest is
  /// the run [-], in (0, 1).
  Real entrance_share = 0.4;
  /// Exponents p of the bow's and the stern's ends, in [1.5, 6] [-].
  Real bow_exponent = 2.0;
  Real stern_exponent = 2.0;
  /// Share of the entrance, from the bow, over which the keel rises to the
  /// pole (the forefoot), in (0, 1] [-].
  Real forefoot_share = 0.25;
  /// Share of the run, from the stern, over which the buttock rises, (0, 1] [-].
  Real stern_rise_share = 0.5;
};

/// The hull surface and its exact integrals.
class ShipHullForm {
 public:
  /// Validates the options and solves the midbody length (and the beam when
  /// it is 0). Throws InputError naming the option, e.g. a block coefficient
  /// above the section coefficient or below what the end shapes allow.
  explicit ShipHullForm(const ShipHullFormOptions& options);

  Real length() const { return m_o.length; }
  Real beam() const { return m_beam; }
  Real draught() const { return m_o.draught; }
  /// Section exponent n(x) and its slope dn/dx.
  Real section_exponent(Real x) const;
  Real section_exponent_slope(Real x) const;
  /// The larger end exponent: b and d vanish like the distance to the pole
  /// to the power 1/p, so samples graded like that power resolve them.
  Real largest_end_exponent() const;
  /// x where the parallel midbody starts and ends [m].
  Real midbody_start() const { return m_x_fore; }
  Real midbody_end() const { return m_x_aft; }

  /// Half-breadth b(x) at the waterline and depth d(x) of the section [m],
  /// zero at and beyond the poles.
  Real half_breadth(Real x) const;
  Real depth(Real x) const;
  /// dB/dx and dd/dx, for x strictly between the poles [1].
  Real half_breadth_slope(Real x) const;
  Real depth_slope(Real x) const;

  /// Surface point at station x and section angle θ ∈ [0, π]:
  /// y = b · sgn(cos θ)|cos θ|^(2/n), z = d · |sin θ|^(2/n) (θ = 0 the +y
  /// waterline, π/2 the keel, π the −y waterline).
  Vec3 point(Real x, Real theta) const;
  /// Outward unit normal there (∇ of the implicit form); exactly ∓x at the
  /// bow and stern poles.
  Vec3 normal(Real x, Real theta) const;

  /// Midship section coefficient C_M(n_M) [-].
  Real section_coefficient() const;
  /// Displaced volume C_B · L · B · T [m³] (the solved midbody makes it so).
  Real volume() const;
  /// Centre of buoyancy (x_B, 0, z_B) by quadrature of the sections [m].
  Vec3 centre_of_buoyancy() const;
  /// One-line description for the grid's notes.
  std::string describe() const;

 private:
  // Where x lies in the ends: the coordinates u ∈ [0, 1] of the plan and of
  // the profile (0 up to where each starts falling), du/dx of each, and the
  // end's exponent.
  struct End {
    Real u_plan, u_profile, rate_plan, rate_profile, p;
  };
  End end_at(Real x) const;
  Real end_fullness(bool bow) const;

  ShipHullFormOptions m_o;
  Real m_beam = 0;
  Real m_x_fore = 0, m_x_aft = 0;  // parallel midbody [x_fore, x_aft]
};

/// Section coefficient Γ(1 + 1/n)² / Γ(1 + 2/n) of a half superellipse of
/// exponent n: its area over that of the enclosing rectangle [-].
Real superellipse_section_coefficient(Real n);

/// Fullness of an end of the form, its volume over that of the midbody over
/// the same length: ∫₀¹ g h C(n(u)) / C(n_M) du with g = q(u), h = q(v(u)),
/// q(u) = (1 − u^p)^(1/p), v = max(0, (u − 1 + λ)/λ) (λ the share of the end
/// over which the depth falls) and n(u) = 2 + (n_M − 2) g h [-].
Real ship_end_fullness(Real p, Real lambda, Real midship_exponent);

}  // namespace oversea
