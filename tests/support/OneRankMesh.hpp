#pragma once
// A whole topology as rank 0's local mesh, no ghosts: the mesh of tests that
// drive a solver or model on one rank.

#include <vector>

#include "mesh/MeshGeometry.hpp"
#include "mesh/Partition.hpp"

namespace oversea::test {

inline LocalMesh one_rank_mesh(const MeshTopology& t) {
  return extract_local_mesh(t, compute_geometry(t), std::vector<int>(t.n_cells(), 0), 0);
}

}  // namespace oversea::test
