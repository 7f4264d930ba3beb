#pragma once
// Body-fitted grid about a ship hull below its waterline (ShipHullForm): the
// wall is offset in wall-clustered layers, over the half section under the
// waterline or the quarter on one side of the centreplane. Grid lines leave
// the wall along its exact normals; away from it they lean off the axis by
// pole_spreading. Near the bow and stern poles every normal of a section
// points nearly along the axis, so rings offset straight along them shrink
// about it into slivers (in the demo's outer layers ahead of the bow, cells
// 0.2-0.4 m around and 4 m deep, where second-order convection diverged);
// the lean opens them up. The hull is convex, so straight offsets cannot
// cross; leaning ones are checked cell by cell (none has folded, even at a
// lean of 1e4). The waterline plane z = 0, the sea surface, is a symmetry
// plane: the grid's faces there form the patch "waterplane" (and the cut at
// y = 0 the patch "centreplane"). Stations and points around each section
// are spaced by a blend of arc length and of the turning of the wall normal,
// so the bilge and the ends get cells where the outer layers fan out.

#include <string>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"
#include "grids/HullSides.hpp"
#include "grids/ShipHullForm.hpp"

namespace oversea {

/// Options of make_ship_hull_grid. Lengths in metres.
struct ShipHullGridOptions {
  /// Stations from bow pole to stern pole.
  Index n_axial = 96;
  /// Cells around the part of the section covered (θ ∈ [0, π] for both
  /// sides, half of it for one).
  Index n_around = 32;
  /// Distance of the outer boundary from the wall [m].
  Real outer_distance = 20.0;
  /// Size of the cells touching the wall, normal to it [m].
  Real first_cell_height = 0.05;
  /// Largest growth ratio between neighbouring layers (when n_radial = 0) [-].
  Real growth_ratio = 1.2;
  /// Layers from wall to outer boundary; 0 takes the fewest growth_ratio allows.
  Index n_radial = 0;
  /// Share of the stations and section points spaced by the turning of the
  /// wall normal rather than by length, in [0, 1) [-].
  Real curvature_weight = 0.5;
  /// Lean of the grid lines off the hull's axis, growing away from the wall
  /// [-]: a line is marched layer by layer along n + w(d) · r, n the wall
  /// normal, r the unit vector of n's part across the axis (in y and z) and
  /// w(d) = pole_spreading · d / outer_distance, taken at mid-layer; the
  /// first layer is exactly along n. It turns the nearly axial lines next to
  /// the poles outward (by up to atan(pole_spreading) at the outer boundary)
  /// and leaves the midbody's, whose normals lie across the axis, as they
  /// are. The price is a longer pole cell in the outer layers (the cap the
  /// lines leave ahead of the pole). 0 offsets straight along the exact
  /// normals (the outer boundary is then the hull's parallel surface).
  Real pole_spreading = 1.0;
  HullSides sides = HullSides::both;
};

/// Builds the grid (patches wall, outer, waterplane and, for one side,
/// centreplane) and the closed body surface: the whole hull below the
/// waterline, both sides, closed by its waterplane, outward. Notes give the
/// form, the layers, the offsets' largest turn from the wall normal, the
/// wetted area and the centre of buoyancy. Throws InputError naming the
/// option, or the cell where layers would cross (and pole_spreading when it
/// is on).
GeneratedGrid make_ship_hull_grid(const ShipHullForm& form, const ShipHullGridOptions& options,
                                  const std::string& grid_name);

}  // namespace oversea
