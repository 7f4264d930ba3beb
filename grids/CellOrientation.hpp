#pragma once
// Orientation of imported cells. MeshBuilder needs cells whose VTK-ordered
// local faces point outward (positive volume); grid files may store mirrored
// cells (a left-handed Plot3D block, a Gmsh prism, a tool's own convention),
// which are recognised by the sign of their volume and reordered.

#include <span>

#include "core/Types.hpp"
#include "mesh/CellShape.hpp"

namespace oversea {

/// Volume of a cell of a standard shape from its vertices in VTK order [m³]:
/// positive when its local faces (CellShape.hpp) point outward, negative for
/// the mirror image. The faces are decomposed as MeshGeometry does.
Real signed_cell_volume(CellShape shape, std::span<const Vec3> vertices);

/// Reorders the vertex indices of a standard-shape cell into its mirror
/// image's VTK order, which reverses the sign of its volume.
void mirror_cell(CellShape shape, std::span<Index> vertices);

/// Whether a vertex index appears twice (a collapsed cell, e.g. a hexahedron
/// on a singular axis after welding).
bool has_repeated_vertex(std::span<const Index> vertices);

}  // namespace oversea
