#pragma once
// Per-grid counts of one overset assembly, for the log, summary.json and tests.

#include <string>

#include "core/Types.hpp"

namespace oversea {

/// What assembly did to one component grid.
struct GridStatistics {
  std::string name;
  Index n_cells = 0;
  Index n_field = 0;
  Index n_receptor = 0;   ///< receptors with donors (orphans not included)
  Index n_hole = 0;       ///< n_body_hole + holes cut implicitly by finer grids
  Index n_body_hole = 0;  ///< cells whose centre lies inside a body
  Index n_orphan = 0;
  /// Receptors that fell back to inverse-distance weights.
  Index n_inverse_distance = 0;
  /// Receptors whose centre lies in no field cell of another grid, interpolated
  /// from the field cells around the receptor or hole cell containing it.
  Index n_indirect_donor = 0;
  /// Receptors whose centre lies in no cell of another grid but just outside
  /// one (within a few per cent of its size): in the sliver between that
  /// grid's warped wall faces and its body's triangulation, outside both.
  Index n_near_donor = 0;
  /// Volume of this grid's non-hole cells whose centre lies in a non-hole cell
  /// of another grid: the region two grids both carry [m³].
  Real overlap_volume = 0;
  /// Wall time spent on this grid's cells (hole cutting, donor search, weights) [s].
  Real seconds = 0;
};

}  // namespace oversea
