#pragma once
// Distribution of one grid's cells over MPI ranks: recursive coordinate
// bisection, extraction of a rank's local mesh with one layer of ghost cells,
// and the halo plan that tells which cells to send to and receive from whom.
//
// Every rank builds the whole grid first (generators are cheap and
// deterministic) and keeps only its part; a parallel reader for imported grids
// would produce the same LocalMesh.

#include <vector>

#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// Who exchanges which cells. Lists are in the same order on both sides
/// (sorted by global cell id), so values travel without ids.
struct HaloPlan {
  std::vector<int> ranks;                      ///< neighbour ranks, ascending
  std::vector<std::vector<Index>> send_cells;  ///< owned local cells sent to ranks[i]
  std::vector<std::vector<Index>> recv_cells;  ///< ghost local cells received from ranks[i]
};

/// One rank's part of a grid.
struct LocalMesh {
  MeshTopology topology;  ///< owned cells first, then ghosts
  MeshGeometry geometry;  ///< copied from the global mesh (ghosts included)
  HaloPlan halo;
  std::vector<int> ghost_rank;  ///< owning rank of each ghost cell (index c − n_owned)
};

/// Splits cells into `n_parts` parts of sizes differing by at most one, by
/// recursive bisection along the longest extent of the centroids' bounding box.
/// Deterministic for given input.
std::vector<int> partition_rcb(const std::vector<Vec3>& cell_centres, int n_parts);

/// Extracts the cells of `rank` (cell_rank[c] == rank) plus one layer of ghost
/// cells from the global mesh and its geometry. `extra_ghosts[r]`, when
/// given (one list per rank, global cells in any order, duplicates and the
/// rank's own cells allowed), are further cells rank r must see although no
/// face joins them to its cells: overset donors of its receptors. They join
/// the ghosts after the face layer and travel in the same halo exchange;
/// every rank passes the same lists, so senders and receivers agree.
LocalMesh extract_local_mesh(const MeshTopology& global, const MeshGeometry& global_geometry,
                             const std::vector<int>& cell_rank, int rank,
                             const std::vector<std::vector<Index>>& extra_ghosts = {});

}  // namespace oversea
