#pragma once
// Face-based unstructured mesh of one component grid (or of one rank's part of
// it): points, faces with owner/neighbour addressing, boundary patches, and the
// cell shapes kept for output. Geometry lives in MeshGeometry.
//
// Face ordering (as OpenFOAM's lduAddressing): internal faces first, sorted by
// owner then neighbour, owner < neighbour, area vector pointing from owner to
// neighbour; then boundary faces grouped patch by patch, area vectors pointing
// out of the domain.
//
// On a partitioned grid the local cells are [0, n_owned_cells) owned by this rank,
// then [n_owned_cells, n_cells) ghost cells owned by other ranks (one layer,
// face neighbours of owned cells). Faces between two ghost cells are not stored;
// ghost cells have no boundary faces. `cell_global_ids` maps local to global.

#include <string>
#include <vector>

#include "core/Types.hpp"
#include "mesh/CellShape.hpp"

namespace oversea {

/// A named group of consecutive boundary faces.
struct Patch {
  std::string name;
  Index first_face = 0;  ///< index of the patch's first face in the mesh's face list
  Index n_faces = 0;
};

/// Topology of a face-based mesh. Built by MeshBuilder; immutable afterwards
/// except through RigidTransform applied to the geometry.
struct MeshTopology {
  std::vector<Vec3> points;  ///< vertex coordinates in the grid's reference frame [m]

  std::vector<Index> face_vertex_offsets;  ///< CSR: face f has vertices [off[f], off[f+1])
  std::vector<Index> face_vertices;
  std::vector<Index> owner;      ///< owner cell of every face
  std::vector<Index> neighbour;  ///< neighbour cell of every internal face (size n_internal_faces)
  std::vector<Patch> patches;

  std::vector<CellShape> cell_shapes;
  std::vector<Index> cell_vertex_offsets;  ///< CSR: standard shapes, VTK vertex order
  std::vector<Index> cell_vertices;        ///< (polyhedra: their distinct vertices)
  std::vector<Index> cell_face_offsets;    ///< CSR: faces of every cell (incl. boundary)
  std::vector<Index> cell_faces;

  Index n_owned_cells = 0;                   ///< cells owned by this rank
  std::vector<GlobalIndex> cell_global_ids;  ///< global id of every local cell

  Index n_cells() const { return static_cast<Index>(cell_shapes.size()); }
  Index n_faces() const { return static_cast<Index>(owner.size()); }
  Index n_internal_faces() const { return static_cast<Index>(neighbour.size()); }
  Index n_points() const { return static_cast<Index>(points.size()); }
  /// Number of vertices of face f.
  Index face_size(Index f) const { return face_vertex_offsets[f + 1] - face_vertex_offsets[f]; }
  /// Index of the patch holding boundary face f, or -1 for an internal face.
  int patch_of_face(Index f) const;
  /// Index of the patch called `name`, or -1.
  int find_patch(const std::string& name) const;
};

/// Rebuilds cell_face_offsets/cell_faces from owner and neighbour.
void build_cell_faces(MeshTopology& topology);

}  // namespace oversea
