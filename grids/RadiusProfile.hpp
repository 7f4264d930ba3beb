#pragma once
// Meridian of a body of revolution about the x axis: the radius r(x) ≥ 0 on
// [x_nose, x_tail], zero at both ends (the poles). The body-of-revolution
// generator walks it by arc length, so the profile is stored as a curve
// (x(s), r(s)) rather than as r(x): a blunt nose has dr/dx → ∞ there.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// A closed meridian from the nose pole to the tail pole, in metres.
class RadiusProfile {
 public:
  /// Spheroid with semi-axis `a` along x and `b` radially, centred at
  /// x = `x_centre` (nose at x_centre − a): prolate for a > b, oblate for a < b,
  /// a sphere for a = b. Throws InputError unless a, b > 0.
  static RadiusProfile spheroid(Real a, Real b, Real x_centre = 0.0);

  /// Tabulated profile, interpolated linearly between samples (so the meridian
  /// is the polyline through them, exactly, and volume and area are those of
  /// the revolved polyline; give dense samples where the body is curved, e.g.
  /// r ∝ √(x − x_nose) at a blunt nose). Requires at least 3 samples, x strictly
  /// increasing, r = 0 at the first and last sample and r > 0 between. Throws
  /// InputError naming the offending sample.
  static RadiusProfile table(std::vector<Real> x, std::vector<Real> r);

  /// x of the nose pole [m].
  Real x_nose() const;
  /// x of the tail pole [m].
  Real x_tail() const;
  /// r(x) [m] for x in [x_nose, x_tail] (0 outside).
  Real radius(Real x) const;
  /// Arc length of the meridian from nose to tail [m].
  Real arc_length() const { return m_length; }
  /// Meridian point (x, r) at arc length s from the nose, s clamped to [0, arc_length].
  Eigen::Vector2d point(Real s) const;
  /// Outward unit normal (n_x, n_r) at arc length s: exactly (−1, 0) at the nose
  /// and (1, 0) at the tail; for a table, the segment's normal, or the bisector
  /// of the two segment normals at a sample.
  Eigen::Vector2d normal(Real s) const;
  /// Volume of the body (4/3·π·a·b² for a spheroid; the revolved polyline's
  /// frusta for a table) [m³].
  Real exact_volume() const;
  /// Surface area of the body (closed form for a spheroid; the revolved
  /// polyline's frusta for a table) [m²].
  Real exact_area() const;
  /// One-line description for notes, e.g. "spheroid a = 1 m, b = 0.5 m".
  std::string describe() const;

 private:
  enum class Kind { spheroid, table };
  RadiusProfile() = default;

  // Spheroid meridian parameter φ ∈ [0, π]: x = x_c − a cos φ, r = b sin φ.
  Real spheroid_speed(Real phi) const;
  Real spheroid_phi(Real s) const;
  std::size_t table_segment(Real s) const;

  Kind m_kind = Kind::spheroid;
  Real m_a = 0, m_b = 0, m_x_centre = 0;  // spheroid
  std::vector<Real> m_x, m_r;             // table samples
  // Cumulative arc length at the table samples, or at the spheroid's
  // equally spaced φ nodes (m_phi_step apart).
  std::vector<Real> m_s;
  Real m_phi_step = 0;
  Real m_length = 0;
};

}  // namespace oversea
