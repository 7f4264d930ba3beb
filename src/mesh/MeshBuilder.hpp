#pragma once
// Builds a MeshTopology from cells given by shape and vertices. Shared faces are
// matched by their vertex sets; every face left unmatched must be declared as a
// boundary face of a named patch.

#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/Mesh.hpp"

namespace oversea {

/// Accumulates points, cells and boundary faces, then builds the topology.
class MeshBuilder {
 public:
  /// Adds a point and returns its index.
  Index add_point(const Vec3& p);
  /// Adds a cell of a standard shape with vertices in VTK order; returns its index.
  Index add_cell(CellShape shape, std::span<const Index> vertices);
  /// Adds a polyhedral cell from its faces (each a vertex loop, any orientation:
  /// the builder orients faces outward from the cell's vertex average).
  Index add_polyhedron(const std::vector<std::vector<Index>>& faces);
  /// Declares a boundary face (vertex loop, any orientation) as part of `patch`.
  void add_boundary_face(std::span<const Index> vertices, const std::string& patch);
  /// Declares the order patches should appear in (optional; otherwise first use).
  void declare_patch(const std::string& patch);

  /// Matches faces and builds the topology. Throws InputError naming the grid
  /// `grid_name` if a face is shared by more than two cells, if a boundary face
  /// matches no cell face, or if a cell face is neither shared nor declared.
  MeshTopology build(const std::string& grid_name) const;

  Index n_points() const { return static_cast<Index>(m_points.size()); }
  Index n_cells() const { return static_cast<Index>(m_shapes.size()); }

 private:
  std::vector<Vec3> m_points;
  std::vector<CellShape> m_shapes;
  std::vector<Index> m_cell_vertex_offsets{0};
  std::vector<Index> m_cell_vertices;
  // Faces of polyhedral cells (others use local_faces of their shape).
  std::unordered_map<Index, std::vector<std::vector<Index>>> m_polyhedron_faces;
  std::vector<std::vector<Index>> m_boundary_faces;
  std::vector<int> m_boundary_patch;
  std::vector<std::string> m_patch_names;
  int patch_index(const std::string& patch);
};

}  // namespace oversea
