#pragma once
// Structured Cartesian background grid: a box of hexahedra, optionally stretched
// per direction, or one cell thick for 2-D runs.
//
// Case keys (`generator: {type: cartesian-box, ...}`, read in GridGenerators.cpp):
// `min`, `max` (corners [m]), `cells: [nx, ny, nz]`, `two_d`, `distortion`, and
// per direction an optional `stretching: {x: {...}, y: {...}, z: {...}}` whose
// `kind` is one of
//   uniform    no further keys (the default);
//   geometric  `growth_ratio`: h[i+1]/h[i] along +axis;
//   both-ends  `first_cell_height` [m]: tanh clustering toward both faces;
//   core       `from`, `to` [m], `core_cells`: a uniform core of `core_cells`
//              cells over [from, to] (inside the box; from may be the min face
//              and to the max face), and the remaining (cells − core_cells)
//              cells outside it, each side growing geometrically from the core cell
//              size h = (to − from)/core_cells toward its box face: the k-th
//              cell out from the core is h·r^k, so the step from the core into
//              the side is r as well. The cells are split between the two sides
//              so their ratios r are as nearly equal as integer counts allow,
//              and each r is solved so its side ends exactly on the box face.
//              Input errors: a ratio below 1 (the sides would be finer than the
//              core: fewer outer cells or more core cells) or above 1.3 (too
//              abrupt: more outer cells), from/to outside the box or from ≥ to,
//              core_cells ≥ cells, or no cell left for a side of nonzero width.
//              Example, a wake core of 0.08 m cells in a 220-cell axis:
//                stretching: {x: {kind: core, from: -2.5, to: 10.0, core_cells: 156}}

#include <string>
#include <vector>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// How the cells of one box direction are distributed.
enum class AxisSpacing {
  uniform,    ///< equal cells
  geometric,  ///< each cell `growth_ratio` times the previous one, along +axis
  both_ends,  ///< two-sided tanh clustering toward both faces of the box
  core,       ///< uniform core over [from, to], geometric growth outside it
};

/// Spacing of one box direction.
struct AxisStretching {
  AxisSpacing kind = AxisSpacing::uniform;
  /// geometric: h[i+1]/h[i] in the +axis direction; > 1 clusters cells toward
  /// the min face, < 1 toward the max face [-].
  Real growth_ratio = 1.0;
  /// both_ends: size of the first and the last cell, at most extent/n [m].
  Real first_cell_height = 0.0;
  /// core: start of the uniform core, at or above the box's min face [m].
  Real from = 0.0;
  /// core: end of the uniform core, at or below the box's max face [m].
  Real to = 0.0;
  /// core: cells in the uniform core, fewer than the direction's cell count;
  /// the rest go to the two sides (see the file comment).
  Index core_cells = 0;
};

/// Largest growth ratio `core` spacing accepts between neighbouring cells
/// outside its core: beyond about 1.3 the truncation error of the stretched
/// cells' second-order schemes dominates, and such a request is a typo in the
/// cell counts more often than an intent [-].
inline constexpr Real k_max_core_growth_ratio = 1.3;

/// One of the box's side patches split in two at a coordinate: faces whose
/// centre lies below `at` along `axis` (0 x, 1 y, 2 z) go to patch `below`,
/// the others to `above` (a flat plate that starts part way along a
/// symmetry plane). Case key `split: [{patch, axis, at, below, above}]`.
struct BoxPatchSplit {
  std::string patch;  ///< x_min, x_max, y_min, y_max, z_min or z_max
  int axis = 0;       ///< along the face, not its normal
  Real at = 0;        ///< [m]
  std::string below, above;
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
  /// Side patches split in two (each side at most once).
  std::vector<BoxPatchSplit> splits;
};

/// Builds the box: nx·ny·nz hexahedra, patches x_min, x_max, y_min, y_max,
/// z_min, z_max (or back, front when two_d), in that order; no body surface.
/// Throws InputError naming the offending option.
GeneratedGrid make_cartesian_box(const CartesianBoxOptions& options, const std::string& grid_name);

}  // namespace oversea
