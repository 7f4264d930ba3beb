#pragma once
// A parametric submarine hull meridian with the proportions of the study's
// DRDC-STR-like submarine (shared/PHYSICS.md, "Geometry": L = 70 m, L/D = 8.75,
// rounded nose, cylindrical midbody, parabolic tail; its exact offsets are in a
// report we do not have). From the nose:
//
//   nose     r = R · (1 − ξ²)^(1/n),  ξ = 1 − x/L_nose        (Myring's nose
//            form, Aeronautical Quarterly 27, 1976: n = 2 is an ellipse);
//   midbody  r = R;
//   tail     r = R · (1 − η^m),  η = (x − x_tail_start)/Λ      (m = 2 parabolic),
//            cut where r falls to tail_cap_fraction · R and closed by a
//            spherical cap centred on the axis and tangent to the tail there,
//            so the tail pole is round (r ∝ √(L − x)) and the O-grid's pole
//            prisms are well shaped. Λ is solved so the pole lands at x = L.
//
// Lengths in metres, x from 0 at the nose.

#include "core/Types.hpp"
#include "grids/RadiusProfile.hpp"

namespace oversea {

/// Options of submarine_meridian; the names are the case keys of
/// `profile: {type: submarine, ...}`. The default fractions give a hull of
/// ≈ 2950 m³, ≈ 3020 t of sea water (1025 kg/m³), close to the study's
/// ≈ 3000 t displacement.
struct SubmarineMeridianOptions {
  /// Overall length L, nose pole to tail pole [m].
  Real length = 70.0;
  /// L / D, D the midbody diameter [-].
  Real length_to_diameter = 8.75;
  /// Nose length over L, nose pole to the start of the midbody [-].
  Real nose_fraction = 0.15;
  /// Tail length over L, end of the midbody to the tail pole (cap included) [-].
  Real tail_fraction = 0.25;
  /// Nose exponent n, in [1.5, 6]: r ∝ x^(1/n) at the pole; 2 is elliptic,
  /// larger is fuller (blunter), smaller is finer [-].
  Real nose_exponent = 2.0;
  /// Tail exponent m, in [1.5, 6]: 2 is parabolic, larger is fuller; m > 1
  /// makes the tail meet the midbody tangentially [-].
  Real tail_exponent = 2.0;
  /// Hull radius where the spherical tail cap begins, over R, in (0, 0.5] [-].
  Real tail_cap_fraction = 0.1;
  /// Table intervals on each of nose, tail and cap (the midbody is one
  /// straight segment), at least 4.
  int samples_per_segment = 256;
};

/// Where the tail cap sits, derived from the options (all in metres).
struct SubmarineTailCap {
  /// Λ: the length over which R · (1 − η^m) would close to a point.
  Real cone_length = 0;
  /// Axial position and hull radius where the cap meets the tail.
  Real joint_x = 0, joint_radius = 0;
  /// Centre of the cap's sphere (on the axis) and its radius; centre_x +
  /// sphere_radius = L.
  Real centre_x = 0, sphere_radius = 0;
};

/// Solves the tail for the cap that closes it at x = L. Throws InputError
/// naming the offending option and its admissible range.
SubmarineTailCap submarine_tail_cap(const SubmarineMeridianOptions& options);

/// The meridian as a table: nose samples at x = L_nose · u^n (u uniform, so r
/// is nearly linear in u at the blunt pole), tail uniform in η, cap uniform in
/// the sphere's angle. Throws InputError naming the offending option and its
/// admissible range (e.g. nose_fraction + tail_fraction > 1).
RadiusProfile submarine_meridian(const SubmarineMeridianOptions& options);

}  // namespace oversea
