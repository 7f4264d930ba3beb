#pragma once
// The structured topology of hull O-grids: stations i = 0 … n_axial along a
// body from one pole to the other, k = 0 … n_around around it, layers
// j = 0 … n_radial out from the wall. At the poles (i = 0 and n_axial) a ring
// collapses to one point per layer, so the cells touching them are prisms and
// all others hexahedra. The ring is closed (k wraps) about a whole body, or
// open for a sector of it (half a hull on a symmetry plane), whose end faces
// are then patches.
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

/// Counts and the patch names of a polar grid.
struct PolarGridLayout {
  Index n_axial = 0;
  Index n_around = 0;
  Index n_radial = 0;
  /// Closed ring (k = n_around is k = 0) or an open sector.
  bool closed_ring = true;
  /// Patches of the open sector's faces at k = 0 and at k = n_around.
  std::string first_side_patch, last_side_patch;
};

/// Point (i, j, k) of the grid; the poles (i = 0, n_axial) are called with k = 0.
using PolarPoint = std::function<Vec3(Index i, Index j, Index k)>;

/// Builds the grid with patches "wall" (j = 0), "outer" (j = n_radial) and,
/// for an open sector, the two side patches (which may share a name). Checks
/// every cell corner (the volume of the corner's three edges must be
/// positive) and throws InputError starting with `where`, naming the cell's
/// station, layer and position, if one folds.
MeshTopology build_polar_grid(const PolarGridLayout& layout, const PolarPoint& point,
                              const std::string& grid_name, const std::string& where);

/// A surface with the wall's topology (layer 0 of a polar grid): stations
/// i = 0 … n_axial with poles at both ends, k = 0 … n_around around (wrapping
/// when `closed_ring`), quads split in two and triangle fans at the poles,
/// outward for the orientation above. `point(i, k)` gives the points (called
/// with k = 0 at the poles). An open ring leaves the surface open along its
/// side edges, for the caller to close.
SurfaceMesh polar_surface(Index n_axial, Index n_around, bool closed_ring,
                          const std::function<Vec3(Index i, Index k)>& point,
                          const std::string& name);

}  // namespace oversea
