#pragma once
// Body-fitted grid about a body of revolution (hull without appendages): the
// meridian is offset along its normals with wall-clustered layers, then the
// meridian grid is revolved about the x axis. Cells touching the axis at the
// nose and tail are prisms; all others hexahedra.

#include <string>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"
#include "grids/RadiusProfile.hpp"

namespace oversea {

/// Which part of the body the grid revolves over: all of it, or the half on
/// one side of a symmetry plane through the axis (y = 0 or z = 0), whose two
/// cut faces become the patch "symmetry". The body surface is always whole.
enum class RevolutionSector { full, y_positive, y_negative, z_positive, z_negative };

/// Case-file name of a sector: "full", "y-positive", …
std::string to_string(RevolutionSector sector);

/// Options of make_body_of_revolution. Lengths in metres.
struct BodyOfRevolutionOptions {
  /// Meridian cells from nose to tail, distributed by arc length.
  Index n_axial = 64;
  /// Arc length of the first and last meridian cells (two-sided tanh
  /// clustering toward nose and tail), at most arc_length/n_axial; 0 spaces the
  /// stations uniformly by arc length [m].
  Real end_spacing = 0.0;
  /// Cells around the axis (over the sector).
  Index n_around = 32;
  /// The part of the revolution the grid covers.
  RevolutionSector sector = RevolutionSector::full;
  /// Distance of the outer boundary from the wall, measured along the (curved)
  /// grid lines leaving the wall [m].
  Real outer_distance = 1.0;
  /// Size of the cells touching the wall, normal to it [m].
  Real first_cell_height = 1e-3;
  /// Largest growth ratio between neighbouring layers [-] (only used when
  /// n_radial = 0).
  Real growth_ratio = 1.15;
  /// Layers from wall to outer boundary; 0 takes the fewest layers allowed by
  /// growth_ratio, any other count solves the growth ratio.
  Index n_radial = 0;
  /// Smoothing of the offset directions away from the wall [-]: at distance d
  /// the grid lines follow the wall normal angle averaged (Gaussian, along the
  /// meridian) over a width normal_smoothing · d, so lines leave the wall
  /// orthogonally and do not cross in concave regions (a concave turn of θ rad
  /// is safe for roughly normal_smoothing > θ). 0 offsets straight along the
  /// wall normals (the outer boundary is then the exact parallel surface of a
  /// convex body).
  Real normal_smoothing = 1.0;
};

/// Builds the grid: n_axial · n_around · n_radial cells (2 · n_around · n_radial
/// of them prisms at the poles), patches wall and outer (and symmetry for a
/// half). The body surface is the whole revolved meridian polyline (quads
/// split in two, triangle fans at the poles), outward; the wall points are
/// among its points. Throws InputError naming the bad
/// option, or if offset layers would cross (a meridian cell not strictly convex).
GeneratedGrid make_body_of_revolution(const RadiusProfile& profile,
                                      const BodyOfRevolutionOptions& options,
                                      const std::string& grid_name);

}  // namespace oversea
