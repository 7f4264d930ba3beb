#pragma once
// The flow of an overset case on one composite mesh: the component grids
// placed in the inertial frame and joined (mesh/MeshCombination), and the
// assembly's receptor rows and holes translated to the local cells of this
// rank's part of it.

#include <vector>

#include "assembly/OversetConnectivity.hpp"
#include "fv/OversetRows.hpp"
#include "mesh/Partition.hpp"
#include "sim/ComponentGrid.hpp"

namespace oversea {

/// The composite grid and where each component grid's cells start in it.
struct CompositeGrid {
  ComponentGrid grid;              ///< patches named "<grid>/<patch>", identity transform
  std::vector<Index> cell_offset;  ///< size grids + 1
};

/// Joins the grids as placed. Collective-free; every rank does the same.
CompositeGrid combine_grids(const std::vector<ComponentGrid>& grids);

/// This rank's part of the composite grid (partitioned by position like any
/// grid), with every donor of its receptors among its ghosts: a receptor's
/// donors sit on another grid at the same place, usually on the same rank,
/// but near a partition boundary they may lie beyond the face layer.
/// Collective-free; every rank passes the same connectivity.
/// `more_ghosts[r]`, if given, are further cells rank r must hold as ghosts
/// (moving grids: sim/MovingOverset's overlap_ghosts).
LocalMesh partition_composite(const CompositeGrid& composite,
                              const OversetConnectivity& connectivity, int n_ranks, int rank,
                              const std::vector<std::vector<Index>>& more_ghosts = {});

/// The rank of every composite cell, as partition_composite assigns them.
std::vector<int> composite_cell_ranks(const CompositeGrid& composite, int n_ranks);

/// Roles and receptor stencils of `local`'s cells (local indices). Orphans
/// become holes (they keep their value; max_orphans limits how many). Throws
/// std::logic_error when a donor is neither owned nor a ghost on this rank
/// (`local` was not made by partition_composite).
OversetRows overset_rows(const OversetConnectivity& connectivity,
                         const std::vector<Index>& cell_offset, const LocalMesh& local);

}  // namespace oversea
