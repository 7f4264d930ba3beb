#pragma once
// Structured Cartesian background grid: a box of hexahedra, optionally stretched
// per direction, or one cell thick for 2-D runs.

#include <string>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// How the cells of one box direction are distributed.
enum class AxisSpacing {
  uniform,    ///< equal cells
  geometric,  ///< each cell `growth_ratio` times the previous one, along +axis
  both_ends,  ///< two-sided tanh clustering toward both faces of the box
};

/// Spacing of one box direction.
struct AxisStretching {
  AxisSpacing kind = AxisSpacing::uniform;
  /// geometric: h[i+1]/h[i] in the +axis direction; > 1 clusters cells toward
  /// the min face, < 1 toward the max face [-].
  Real growth_ratio = 1.0;
  /// both_ends: size of the first and the last cell, at most extent/n [m].
  Real first_cell_height = 0.0;
};

/// Options of make_cartesian_box. Extents in metres, in the grid's frame.
struct CartesianBoxOptions {
  Real x_min = 0.0, x_max = 1.0;
  Real y_min = 0.0, y_max = 1.0;
  Real z_min = 0.0, z_max = 1.0;
  /// Cell counts per direction (nz and z_spacing are ignored when two_d).
  Index nx = 10, ny = 10, nz = 10;
  AxisStretching x_spacing, y_spacing, z_spacing;
  /// One cell layer in z, with the z faces named `back` (z_min) and `front`
  /// (z_max) instead of z_min and z_max.
  bool two_d = false;
  /// Smooth distortion of the interior points, for verification on skewed,
  /// non-orthogonal hexahedra: with unit coordinates s = (x − x_min)/L_x, …,
  /// δx = a·L_x·sin(πs_x)·sin(2πs_y), δy = a·L_y·sin(πs_y)·sin(2πs_x) and
  /// (3-D) δz = a·L_z·sin(πs_z)·sin(2πs_x). The box faces stay plane, and
  /// the mapping is the same at every resolution, so a grid sequence refines
  /// one curvilinear grid. 0 leaves the box Cartesian; |a| < 1/(2π) keeps
  /// every cell valid [-].
  Real distortion = 0.0;
};

/// Builds the box: nx·ny·nz hexahedra, patches x_min, x_max, y_min, y_max,
/// z_min, z_max (or back, front when two_d), in that order; no body surface.
/// Throws InputError naming the offending option.
GeneratedGrid make_cartesian_box(const CartesianBoxOptions& options, const std::string& grid_name);

}  // namespace oversea
