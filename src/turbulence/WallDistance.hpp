#pragma once
// Distance from every local cell centre to the nearest wall face of any
// grid on any rank: the d of the SST blending functions. The wall faces are
// split into triangles, gathered from every rank and searched with a tree
// (assembly/SurfaceDistance), so a cell finds the nearest wall even when it
// belongs to another grid or rank.

#include <vector>

#include "core/Communicator.hpp"
#include "fv/FvGeometry.hpp"
#include "mesh/Mesh.hpp"

namespace oversea {

/// Wall distance of every local cell (owned and ghost) [m]. `points` are
/// the local mesh's points in the frame of `geometry`'s cell centres;
/// `wall_patches` the indices of the wall patches. Only owned cells' faces
/// are taken (ghosts' faces are another rank's). Throws InputError when no
/// rank has a wall face. Collective.
std::vector<Real> wall_distance(const MeshTopology& topology, const std::vector<Vec3>& points,
                                const FvGeometry& geometry, const std::vector<Index>& wall_patches,
                                const Communicator& comm);

}  // namespace oversea
