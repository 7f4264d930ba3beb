#pragma once
// Exact point-in-cell test for any star-shaped cell (hexahedra, prisms,
// pyramids, tetrahedra and polyhedra, with warped faces): the cell is split
// into tetrahedra (cell centre, face centre, edge) — the decomposition
// compute_geometry integrates over — and the point is tested against each.

#include "core/Types.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// True when `point` (grid reference frame) lies in cell `cell`, within a
/// barycentric tolerance `tolerance` (dimensionless; points on a shared face
/// belong to both cells).
bool point_in_cell(const MeshTopology& topology, const MeshGeometry& geometry, Index cell,
                   const Vec3& point, Real tolerance = 1e-9);

}  // namespace oversea
