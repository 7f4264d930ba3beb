#pragma once
// A sail or fin: a symmetric NACA four-digit section (NacaSection, closed
// trailing edge rounded by a small circle so the outline is smooth and
// convex) along its span, closed at both ends by rounded caps. In the
// appendage's own frame x runs along the chord from the root's leading edge,
// y across the section, z along the span from the root plane (z = 0, where
// the appendage meets its hull) to the tip at z = span. Below the root plane
// the root section continues for `root_depth` (inside the hull, which cuts
// those cells away) and then closes the same way.
//
// Sections taper linearly about the taper axis, λ(z) = 1 + (taper − 1) z /
// span above the root plane. On a cap of height h the section is the Minkowski
// combination σK + (1 − σ)L of the outline K and a chord segment L (the
// chord less h at each edge), σ = √(1 − s²) with s the distance into the cap
// over h: a convex body (its support function is concave in z) whose
// thickness vanishes at the end while its chord does not, so the end is a
// line the grid folds its two sides onto, and the wall-normal layers over a
// convex body cannot cross. Scaling chord and thickness by different factors
// instead would not be convex.
//
// The tip cap can instead be elliptic, as SUBOFF's sail's is (Groves, Huang &
// Chang 1989): above the cap's base every chordwise station is a quarter
// ellipse whose height is κ times the local half-thickness Y(x), a² + s²/κ² ≤
// Y(x)² (κ = ½ for SUBOFF), so the crest rises and falls with the thickness
// and meets the base at both edges. Its stations are the level cap's
// Minkowski sections (planar curves shrinking to the chord segment) lifted
// vertically onto that surface: the same folded topology, with the crest
// segment as the fold. The surface is convex when Y is concave.
//
// A ring position r ∈ [0, ring_length()) walks a section counter-clockwise
// seen from the tip: the outline from the leading edge along the −y side to
// its thickest point, the −y flat of length (1 − σ)|L| (r of one unit), the
// outline round the trailing edge to the +y thickest point, the +y flat
// (one unit), and the outline back to the leading edge.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "grids/SectionThickness.hpp"

namespace oversea {

/// The thickness distribution of an appendage's section.
enum class SectionProfile { naca, suboff_sail, suboff_fin };

/// The tip cap: a level crest with a rounded planform, or elliptic stations
/// whose height follows the section's thickness (SUBOFF's sail).
enum class TipCapShape { level, elliptic };

/// The appendage's parameters; the names are the case keys of
/// `generator: {type: naca-appendage, section: {...}}`. Lengths in metres.
struct AppendageFormOptions {
  /// Chord at the root plane [m]; the STR-like sail's is 1.5 D = 12 m.
  Real chord = 12.0;
  /// The section: NACA 00tt (`thickness_ratio`), or SUBOFF's sail or stern
  /// appendage section (their own thickness).
  SectionProfile profile = SectionProfile::naca;
  /// Thickness over chord of the NACA 00tt section [-]; 0.20 for the sail.
  Real thickness_ratio = 0.20;
  /// Root plane to the tip [m]; the sail's is 6/7 D = 6.857 m.
  Real span = 6.857;
  /// Tip chord over root chord (linear between) [-].
  Real taper = 1.0;
  /// The chord fraction that stays in line as the chord tapers: 0 a straight
  /// leading edge, 0.5 mid-chord, 1 a straight trailing edge (SUBOFF's
  /// stern appendages), of the chord the rounded trailing edge leaves [-].
  Real taper_axis = 0.5;
  /// Height of the tip cap [m]; 0 takes half the tip section's thickness.
  /// For an elliptic cap, the height above the thickest point: elsewhere it
  /// is in proportion to the local thickness.
  Real tip_cap = 0.0;
  /// The tip cap's shape.
  TipCapShape tip_cap_shape = TipCapShape::level;
  /// Length of full root section below the root plane, inside the hull [m].
  Real root_depth = 1.0;
  /// Radius of the rounded trailing edge over chord [-]; the rounding
  /// shortens the chord by about 3.25 radii for NACA 0020.
  Real trailing_edge_radius = 0.002;
};

/// The appendage surface: a unit-chord outline sampled densely, swept along
/// the span.
class AppendageForm {
 public:
  /// Validates the options and samples the outline. Throws InputError naming
  /// the option (e.g. a tip cap taller than the span).
  explicit AppendageForm(const AppendageFormOptions& options);

  /// z of the root and tip ends, where the thickness vanishes [m].
  Real z_root_end() const { return m_z_root_end; }
  Real z_tip_end() const { return m_o.span; }
  /// z where the tip cap starts [m].
  Real z_cap_start() const { return m_z_cap; }
  /// Chord [m] and thickness ratio at the root plane.
  Real chord() const { return m_o.chord; }
  Real thickness_ratio() const { return m_section.thickness_ratio(); }
  /// The cap blend σ(z) (1 off the caps, 0 at the ends) and the taper λ(z).
  Real cap_blend(Real z) const;
  Real taper(Real z) const;
  /// The section's extent along the chord and across it at z [m].
  Real section_length(Real z) const;
  Real section_thickness(Real z) const;

  /// Number of outline samples; the ring length is samples() + 2.
  Index samples() const { return static_cast<Index>(m_points.size()); }
  Real ring_length() const { return static_cast<Real>(samples() + 2); }
  /// Ring positions at which a section's measure (length, turning) should be
  /// sampled: the outline's samples and points along the flats.
  std::vector<Real> ring_samples() const;
  /// Unit-chord outline point and outward unit normal at outline position q
  /// ∈ [0, samples()) (linear between samples).
  Eigen::Vector2d outline_point(Real q) const;
  Eigen::Vector2d outline_normal(Real q) const;

  /// Surface point and outward unit normal at span position z and ring
  /// position r; the normal is exactly −z at the root end, and +z at a level
  /// tip's. On an elliptic cap z is the station's parameter, the height the
  /// crest would have at the thickest point: its points lie below it.
  Vec3 point(Real z, Real r) const;
  Vec3 normal(Real z, Real r) const;

  /// Area of the unit-chord outline [-] (the sampled polygon's).
  Real section_area() const { return m_area; }
  /// Volume of the whole body, root end to tip [m³].
  Real volume() const;
  /// One-line description for the grid's notes.
  std::string describe() const;

 private:
  // Where a ring position lies: the outline position, and the point of the
  // flat it is combined with.
  struct RingPoint {
    Real q;  // outline position
    Real l;  // the segment L's point, −1 at its leading end to +1 at its trailing
  };
  RingPoint ring_point(Real r) const;
  // The outline samples either side of position q, and the weight of the next.
  struct Between {
    std::size_t i, next;
    Real w;
  };
  Between between(Real q) const;
  // The cap blend's slope dσ/dz and the taper's dλ/dz [1/m].
  Real cap_blend_slope(Real z) const;
  Real taper_slope(Real z) const;
  // Half the segment L's length over chord on the cap that z lies on.
  Real half_flat(Real z) const;
  // The taper of the station's planar curve: λ(z), or on an elliptic cap
  // that of its base.
  Real plan_taper(Real z) const;
  bool on_elliptic_cap(Real z) const { return m_kappa > 0 && z > m_z_cap; }
  // The planar curve's point at z and ring position r, in unit chords.
  Eigen::Vector2d plan_point(Real z, const RingPoint& rp) const;
  // The unit-chord outline's half-thickness and the −y side's outward normal
  // at chord position x, from the section's equations and the trailing
  // edge's circle (exact, so an elliptic cap's normal is its surface's).
  struct SideAt {
    Real half_thickness;
    Eigen::Vector2d normal;
  };
  SideAt lower_side_at(Real x) const;

  AppendageFormOptions m_o;
  SectionThickness m_section;
  Real m_z_cap = 0, m_tip_cap = 0, m_root_cap = 0, m_z_root_end = 0;
  std::vector<Eigen::Vector2d> m_points, m_normals;
  Index m_thickest = 0;  // outline sample of the −y side's thickest point
  Real m_area = 0, m_width = 0;
  Real m_trailing_edge = 1;  // x/c of the rounded trailing edge's tip
  // Where the trailing edge's circle meets the section, and its centre.
  Real m_x_tangent = 1, m_x_centre = 1;
  // An elliptic tip cap's height over the local half-thickness (0 for a
  // level cap), and ∫ y² dx over the unit outline's −y half.
  Real m_kappa = 0, m_square_integral = 0;
};

}  // namespace oversea
