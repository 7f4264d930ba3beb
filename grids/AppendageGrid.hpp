#pragma once
// Body-fitted O-grid about a sail or fin (AppendageForm): stations along the
// span from the root end (inside the hull, whose body cuts those cells as
// holes) to the tip, rings around each section folded onto themselves at
// both ends (PolarEnd::fold), and wall-clustered
// layers along the exact wall normals (the body is convex, so they cannot
// cross). Stations and ring points are spaced by a blend of length and of
// the turning of the wall normal, so the leading and trailing edges and the
// tip's rim get cells where the offset layers fan out.

#include <string>

#include "core/Types.hpp"
#include "grids/AppendageForm.hpp"
#include "grids/GeneratedGrid.hpp"
#include "grids/HullSides.hpp"

namespace oversea {

/// Options of make_appendage_grid. Lengths in metres.
struct AppendageGridOptions {
  /// Stations from the root end to the tip.
  Index n_span = 32;
  /// Cells around each section (even).
  Index n_around = 48;
  /// Distance of the outer boundary from the wall [m].
  Real outer_distance = 4.0;
  /// Size of the cells touching the wall, normal to it [m].
  Real first_cell_height = 0.02;
  /// Largest growth ratio between neighbouring layers (when n_radial = 0) [-].
  Real growth_ratio = 1.2;
  /// Layers from wall to outer boundary; 0 takes the fewest growth_ratio allows.
  Index n_radial = 0;
  /// Share of the stations spaced by the turning of the wall normal rather
  /// than by length, in [0, 1) [-]; ring points sit at cosine-spaced chord
  /// fractions.
  Real curvature_weight = 0.5;
  /// The part of the section covered: both sides, or the half on one side of
  /// the chord plane y = 0 (a symmetry plane through the body), whose cut
  /// faces form the patch "symmetry".
  HullSides sides = HullSides::both;
};

/// Builds the grid (patches wall and outer, and symmetry for one side) and
/// the closed body surface (always the whole appendage).
/// Throws InputError naming the option, or the cell where layers would cross.
GeneratedGrid make_appendage_grid(const AppendageForm& form, const AppendageGridOptions& options,
                                  const std::string& grid_name);

}  // namespace oversea
