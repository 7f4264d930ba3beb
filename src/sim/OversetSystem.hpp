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

/// Roles and receptor stencils of `local`'s cells (local indices). Orphans
/// become holes (they keep their value; max_orphans limits how many). Throws
/// InputError when a donor is neither owned nor a ghost on this rank (overset
/// across ranks needs donor halos, which come with the parallel assembly).
OversetRows overset_rows(const OversetConnectivity& connectivity,
                         const std::vector<Index>& cell_offset, const LocalMesh& local);

}  // namespace oversea
