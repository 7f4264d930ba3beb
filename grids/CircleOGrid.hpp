#pragma once
// O-grid about a circular cylinder whose axis is the z axis: 2-D (one cell
// layer in z) or extruded to 3-D. The grid is centred on the origin.

#include <string>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// Options of make_circle_o_grid. Lengths in metres.
struct CircleOGridOptions {
  Real radius = 0.5;        ///< radius of the wall (the cylinder) [m]
  Real outer_radius = 5.0;  ///< radius of the outer boundary [m]
  Index n_around = 64;      ///< cells around the circumference
  /// Radial size of the cells touching the wall [m].
  Real first_cell_height = 0.01;
  /// Largest radial growth ratio between neighbouring layers [-] (only used
  /// when n_radial = 0).
  Real growth_ratio = 1.15;
  /// Radial layers; 0 takes the fewest layers allowed by growth_ratio, any other
  /// count solves the growth ratio from first_cell_height.
  Index n_radial = 0;
  /// Extent in z, the grid spanning z ∈ [−thickness/2, thickness/2] [m].
  Real thickness = 1.0;
  /// Cell layers in z: 1 makes a 2-D grid (patches back, front), more make an
  /// extruded 3-D grid (patches z_min, z_max).
  Index n_z = 1;
};

/// Builds the O-grid: n_around · n_radial · n_z hexahedra; patches wall, outer,
/// then back, front (n_z = 1) or z_min, z_max (n_z > 1). The body surface is the
/// cylinder over the grid's z extent (side through the wall points, and end caps
/// fanned about the axis), outward. Throws InputError naming the bad option.
GeneratedGrid make_circle_o_grid(const CircleOGridOptions& options, const std::string& grid_name);

}  // namespace oversea
