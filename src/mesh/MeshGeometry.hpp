#pragma once
// Geometry of a face-based mesh: face area vectors and centroids, cell volumes
// and centroids. Warped faces are decomposed into triangles about the face's
// vertex average; cells into pyramids about the average of their face centres
// (the OpenFOAM primitiveMesh construction), so closed cells have Σ S_f = 0 to
// round-off and planar-faced cells satisfy the divergence theorem exactly for
// affine fields.

#include <vector>

#include "mesh/Mesh.hpp"

namespace oversea {

/// Geometric quantities of every face and cell of a mesh [SI units].
struct MeshGeometry {
  std::vector<Vec3> face_area;    ///< area vector S_f (owner → neighbour, or outward) [m²]
  std::vector<Vec3> face_centre;  ///< area-weighted centroid [m]
  std::vector<Vec3> cell_centre;  ///< volume-weighted centroid [m]
  std::vector<Real> cell_volume;  ///< [m³]
};

/// Computes face and cell geometry from the topology's points. Ghost cells of a
/// partitioned mesh get geometry only from the faces stored locally, so their
/// values must be taken from the global mesh (see extract_local_mesh).
MeshGeometry compute_geometry(const MeshTopology& topology);

/// Area vector and centroid of one polygon (vertex loop) by triangle fan about
/// the vertex average.
void polygon_area_centre(std::span<const Vec3> loop, Vec3& area, Vec3& centre);

}  // namespace oversea
