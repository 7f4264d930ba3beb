#pragma once
// O-grid about a sphere centred on the origin: a cubed-sphere surface (six
// faces, equiangular gnomonic mapping, so no pole singularity) extruded
// radially with wall-clustered layers.

#include <string>

#include "core/Types.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// Options of make_sphere_o_grid. Lengths in metres.
struct SphereOGridOptions {
  Real radius = 0.5;        ///< radius of the wall (the sphere) [m]
  Real outer_radius = 5.0;  ///< radius of the outer boundary [m]
  /// Cells along each edge of each of the six cube faces (6·n² cells per shell).
  Index n_per_edge = 8;
  /// Radial size of the cells touching the wall [m].
  Real first_cell_height = 0.01;
  /// Largest radial growth ratio between neighbouring layers [-] (only used
  /// when n_radial = 0).
  Real growth_ratio = 1.15;
  /// Radial layers; 0 takes the fewest layers allowed by growth_ratio, any other
  /// count solves the growth ratio from first_cell_height.
  Index n_radial = 0;
};

/// Builds the O-grid: 6 · n_per_edge² · n_radial hexahedra on
/// (6 · n_per_edge² + 2) · (n_radial + 1) points; patches wall, outer. The body
/// surface is the wall's cubed-sphere surface, two triangles per quad, outward.
/// Throws InputError naming the bad option.
GeneratedGrid make_sphere_o_grid(const SphereOGridOptions& options, const std::string& grid_name);

}  // namespace oversea
