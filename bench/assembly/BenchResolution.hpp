#pragma once
// Cell counts of the assembly benchmark's grids (BenchConfiguration.hpp),
// all scaled by one linear resolution factor.

#include "core/Types.hpp"

namespace oversea::bench {

/// Cell counts of every grid at one resolution factor.
struct BenchResolution {
  Real factor = 1;  ///< linear resolution relative to the reference counts [-]
  Index background_nx = 0, background_ny = 0, background_nz = 0;
  Index hull_n_axial = 0, hull_n_around = 0, hull_n_radial = 0;
  Index sail_n_axial = 0, sail_n_around = 0, sail_n_radial = 0;
  Index sphere_n_per_edge = 0, sphere_n_radial = 0;

  /// Cells of all grids together.
  Index n_cells() const;
};

/// Counts at linear resolution `factor` (1: about 1.06 M cells).
BenchResolution resolution_for_factor(Real factor);

/// The resolution whose total is closest to `target_cells` (≥ 40 000, so each
/// grid stays a few donor cells deeper than the fringe). Throws InputError
/// otherwise.
BenchResolution resolution_for_cells(Index target_cells);

}  // namespace oversea::bench
