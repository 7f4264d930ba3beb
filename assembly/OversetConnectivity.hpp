#pragma once
// The product of one overset assembly (STYLE.md §3): immutable once returned,
// replaced whole at the next update. It holds no field value.
//
// Receptor rows of the flow equations are u_r − Σ_k w_k u_{d_k} = 0 with, for
// receptor i, entries k ∈ [donor_offsets[i], donor_offsets[i+1]) of donors and
// weights. Cells are named by CellRef (grid index, global cell id), so the rows
// map one-to-one onto FaceMatrix ExtraCoupling entries once the cells are
// numbered in the linear system.

#include <vector>

#include "assembly/CellRef.hpp"
#include "assembly/CellStatus.hpp"
#include "assembly/GridStatistics.hpp"
#include "assembly/InterpolationWeights.hpp"
#include "core/Types.hpp"

namespace oversea {

/// Overset connectivity of all component grids at one update.
struct OversetConnectivity {
  /// Status of every cell, per grid (index as in the OversetGrid list), per cell.
  std::vector<std::vector<CellStatus>> status;
  /// Receptors with donors, sorted by (grid, cell).
  std::vector<CellRef> receptors;
  /// Per grid, per cell: index into `receptors`, or −1.
  std::vector<std::vector<Index>> receptor_index;
  /// CSR over receptors: receptor i has donors [donor_offsets[i], donor_offsets[i+1]).
  std::vector<Index> donor_offsets{0};
  /// Donor cells, all field cells of one grid. Entry donor_offsets[i] is the
  /// cell containing receptor i's centre and the rest its field face
  /// neighbours, except for indirect_donor_cases (see there).
  std::vector<CellRef> donors;
  /// Interpolation weights, aligned with `donors`; Σ = 1 per receptor.
  std::vector<Real> weights;
  /// Per receptor: how its weights were computed.
  std::vector<InterpolationMethod> methods;
  /// Receptors whose centre lies in no field cell of another grid, only in a
  /// receptor or hole cell: their donors are the field cells within two face
  /// layers of that cell (indices into `receptors`).
  std::vector<Index> indirect_donor_cases;

  /// A receptor without a valid donor.
  struct Orphan {
    CellRef cell;
    Vec3 location;  ///< cell centre, inertial frame [m]
  };
  /// Orphans, sorted by (grid, cell).
  std::vector<Orphan> orphans;

  /// Per grid, per cell: the cell containing its centre in the grid that would
  /// best resolve it (invalid if none). Pass the connectivity back to assemble
  /// as search hints after a small motion.
  std::vector<std::vector<CellRef>> search_hints;

  /// Per grid, per cell: 1 for a field cell where another grid's field cell
  /// contains its centre and ranks above it (higher priority, else smaller,
  /// by any margin; the grid listed first on a tie). Both grids solve there
  /// (overlaps wider than minimal, see volume_ratio_margin), but the point
  /// is the other grid's: a wall the two share is integrated on that one.
  std::vector<std::vector<char>> outranked;

  std::vector<GridStatistics> statistics;  ///< per grid
  Real seconds = 0;                        ///< wall time of the whole assembly [s]

  /// iblank of every cell of grid `grid` (1 field, 0 hole, −1 receptor, −2 orphan).
  std::vector<int> iblank_of(int grid) const;
  /// Number of receptors with donors.
  Index n_receptors() const { return static_cast<Index>(receptors.size()); }
};

}  // namespace oversea
