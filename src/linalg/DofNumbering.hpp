#pragma once
// PETSc global numbering of the cells of all component grids of one system.
//
// The overset engine solves every grid in one matrix, so the numbering spans a
// list of LocalMeshes (one per grid, this rank's part). On each rank the owned
// cells of grid 0 come first, then those of grid 1, …, numbered contiguously
// from the rank's offset (the sum of the owned counts of lower ranks). Ghost
// cells get the index their owner gave them, fetched through the halo plan.
//
// Stacked local index: the cells (owned and ghost) of grid 0 on this rank, then
// those of grid 1, … For grid 0 it is the plain local cell index. Extra
// couplings of a multi-grid system name their columns by stacked index, so a
// receptor row of grid 1 can couple to a donor cell of grid 0.

#include <petscsys.h>

#include <span>
#include <vector>

#include "core/Communicator.hpp"
#include "mesh/Partition.hpp"

namespace oversea {

/// Global PETSc index of every local (owned and ghost) cell of one or more grids.
class DofNumbering {
 public:
  /// Numbers the cells of `grids` (this rank's part of each grid, all ranks
  /// passing their parts of the same grids in the same order). Collective.
  /// The meshes are read only during construction. Throws InputError if the
  /// total cell count does not fit PETSc's index type.
  DofNumbering(const Communicator& comm, const std::vector<const LocalMesh*>& grids);

  /// Number of grids numbered.
  int n_grids() const { return static_cast<int>(m_stacked_offset.size()) - 1; }
  /// Global index of local cell `cell` (owned or ghost) of grid `grid`.
  PetscInt global(int grid, Index cell) const { return m_global[m_stacked_offset[grid] + cell]; }
  /// Global indices of all local cells of grid `grid`, in local order.
  std::span<const PetscInt> globals(int grid) const;
  /// Global index of the cell with stacked local index `stacked`.
  PetscInt global_of_stacked(Index stacked) const { return m_global[stacked]; }
  /// Stacked local index of local cell `cell` of grid `grid`.
  Index stacked(int grid, Index cell) const { return m_stacked_offset[grid] + cell; }
  /// Number of stacked local cells (owned and ghost, all grids).
  Index n_stacked() const { return m_stacked_offset.back(); }
  /// Local cells (owned and ghost) of grid `grid` on this rank.
  Index n_cells(int grid) const { return m_stacked_offset[grid + 1] - m_stacked_offset[grid]; }

  /// Cells owned by this rank, all grids together (the local size of vectors).
  PetscInt n_owned() const { return m_row_offset.back(); }
  /// Cells of grid `grid` owned by this rank.
  PetscInt n_owned(int grid) const { return m_row_offset[grid + 1] - m_row_offset[grid]; }
  /// Global index of this rank's first owned cell of grid `grid`.
  PetscInt offset(int grid) const { return m_first + m_row_offset[grid]; }
  /// Global index of this rank's first owned cell (of any grid).
  PetscInt first() const { return m_first; }
  /// Position of grid `grid`'s first owned cell in this rank's part of a vector.
  PetscInt row_offset(int grid) const { return m_row_offset[grid]; }
  /// row_offset of every grid, then n_owned(): n_grids() + 1 entries.
  const std::vector<PetscInt>& row_offsets() const { return m_row_offset; }
  /// Cells of all grids on all ranks.
  PetscInt n_global() const { return m_n_global; }

 private:
  std::vector<PetscInt> m_global;       // per stacked local cell
  std::vector<Index> m_stacked_offset;  // n_grids + 1
  std::vector<PetscInt> m_row_offset;   // n_grids + 1, relative to m_first
  PetscInt m_first = 0;
  PetscInt m_n_global = 0;
};

}  // namespace oversea
