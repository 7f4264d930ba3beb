#pragma once
// Several meshes as one: the component grids of an overset case placed in the
// inertial frame and joined into one face-based mesh with disjoint cell sets
// (no face joins two parts; overset receptor rows couple them instead). The
// solver and the partitioner then see one mesh.
//
// Order: cells of part 0, part 1, …; internal faces of part 0, part 1, …,
// then the boundary faces patch by patch, part 0's patches first. Patches are
// renamed "<prefix>/<patch>".

#include <string>
#include <vector>

#include "mesh/Mesh.hpp"
#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// One part: a whole mesh (not a rank's piece), its geometry and points in
/// the frame the combination is in.
struct MeshPart {
  const MeshTopology* topology = nullptr;
  const MeshGeometry* geometry = nullptr;
  const std::vector<Vec3>* points = nullptr;  ///< replaces topology->points
  std::string prefix;                         ///< patch name prefix
};

/// The joined mesh and where each part went.
struct CombinedMesh {
  MeshTopology topology;
  MeshGeometry geometry;
  std::vector<Index> cell_offset;   ///< first cell of each part; size parts + 1
  std::vector<Index> patch_offset;  ///< first patch of each part; size parts + 1
};

/// Joins the parts. Throws std::invalid_argument for a partial mesh (a rank's
/// piece with ghosts) or a geometry of another size.
CombinedMesh combine_meshes(const std::vector<MeshPart>& parts);

}  // namespace oversea
