#pragma once
// Options of overset assembly. Defaults suit a second-order finite-volume
// stencil; none of them needs tuning per case.

#include "core/Types.hpp"

namespace oversea {

/// Options of assemble().
struct AssemblyOptions {
  /// Receptor layers kept between a grid's field cells and its holes. A
  /// second-order face stencil with gradient reconstruction reaches two cells
  /// deep, so 2 keeps every field cell's stencil free of holes.
  int fringe_layers = 2;
  /// Largest number of orphans accepted over all grids; more throws InputError.
  int max_orphans = 0;
  /// Use cell size to choose which grid solves an overlap (implicit hole
  /// cutting, as TIOGA does). When false only bodies and priorities cut: grids
  /// of equal priority both stay field wherever they overlap. Cell volumes are
  /// compared, so 2-D grids (one cell thick) must share the same thickness.
  bool implicit_hole_cutting = true;
  /// A cell defers to another grid only if that grid's cell is smaller by this
  /// factor in volume. Just below 1 each point goes to the finer grid and the
  /// overlap is minimal, so grids of equal resolution do not flip cells back
  /// and forth; smaller values widen the overlap (0.25: each grid solves until
  /// the other is twice as fine in each direction of a 2-D grid).
  Real volume_ratio_margin = 0.999;
  /// Linear weights outside [min_weight, max_weight] fall back to inverse
  /// distance weights (they would amplify noise in the donor values).
  Real min_weight = -0.5;
  /// See min_weight.
  Real max_weight = 1.5;
  /// Linear fits whose scaled normal matrix has a condition number above this
  /// fall back to inverse distance weights.
  Real max_condition = 1e8;
  /// Polynomial degree of the least-squares interpolation: 1 fits a + g·x
  /// over the donor and its face neighbours; 2 fits a full quadratic over
  /// the donor and two layers of its neighbours (exact for quadratics, one
  /// order more), falling back to degree 1 where the fit is poor. Minimal
  /// overlaps amplify interpolation errors (Chesshire & Henshaw 1990), which
  /// is why the higher degree exists.
  int interpolation_degree = 1;
  /// Bodies whose surfaces come closer than this [m] are in contact: a run
  /// stops there (exit status 4), and a case whose bodies start so close is
  /// refused. 0: only touching or crossing surfaces.
  Real contact_clearance = 0.0;
};

}  // namespace oversea
