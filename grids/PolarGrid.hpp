#pragma once
// The structured topology of hull and appendage O-grids: stations
// i = 0 … n_axial along a body from one end to the other, k = 0 … n_around
// around it, layers j = 0 … n_radial out from the wall. At an end (i = 0 or
// n_axial) the ring collapses either to one point per layer, a pole (the
// cells touching it are prisms), or onto a line, a fold: ring points k and
// n_around − k coincide, as where a fin's thickness vanishes at its tip while
// its chord does not (the cells stay hexahedra, and the two sides meet
// across the line). The ring is closed (k wraps) about a whole body, or open
// for a sector of it (half a hull on a symmetry plane), whose end faces are
// then patches.
//
// Orientation: with t along increasing i, n along increasing j and e along
// increasing k, (t × n) · e > 0 must hold (as for a meridian revolved about
// the x axis in the right-handed sense), so cells come out with positive
// volumes.

#include <functional>
#include <string>

#include "core/Types.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// How a ring closes at an end of the body.
enum class PolarEnd { pole, fold };

/// Counts and the patch names of a polar grid.
struct PolarGridLayout {
  Index n_axial = 0;
  Index n_around = 0;
  Index n_radial = 0;
  /// Closed ring (k = n_around is k = 0) or an open sector.
  bool closed_ring = true;
  /// Patches of the open sector's faces at k = 0 and at k = n_around.
  std::string first_side_patch, last_side_patch;
  /// The ends at i = 0 and i = n_axial. A fold on a closed ring needs an even
  /// n_around; on an open ring (the half on one side of the fold's plane) the
  /// end is an ordinary ring whose faces join first_side_patch.
  PolarEnd first_end = PolarEnd::pole, last_end = PolarEnd::pole;
};

/// Point (i, j, k) of the grid; at a pole it is called with k = 0, at a fold
/// of a closed ring with k = 0 … n_around / 2 (k and n_around − k are one
/// point).
using PolarPoint = std::function<Vec3(Index i, Index j, Index k)>;

/// Builds the grid with patches "wall" (j = 0), "outer" (j = n_radial) and,
/// for an open sector, the two side patches (which may share a name). Checks
/// every cell corner (the volume of the corner's three edges must be
/// positive) and throws InputError starting with `where`, naming the cell's
/// station, layer and position, if one folds.
MeshTopology build_polar_grid(const PolarGridLayout& layout, const PolarPoint& point,
                              const std::string& grid_name, const std::string& where);

/// A surface with the wall's topology (layer 0 of a polar grid with
/// `layout`'s counts, rings and ends; n_radial is ignored): quads split in
/// two and triangle fans at poles, outward for the orientation above.
/// `point(i, k)` gives the points, called as PolarPoint is. An open ring
/// leaves the surface open along its side edges, for the caller to close.
SurfaceMesh polar_surface(const PolarGridLayout& layout,
                          const std::function<Vec3(Index i, Index k)>& point,
                          const std::string& name);

}  // namespace oversea
