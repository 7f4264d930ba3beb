#pragma once
// VTK XML output for ParaView (DESIGN.md, "Outputs": vtk/): per-rank grid
// pieces (.vtu) with cell fields, their parallel index (.pvtu), body surfaces
// (.vtp) and time-series collections (.pvd). Every file is written atomically
// (core/AtomicFile.hpp), so a killed run leaves each earlier file readable.
//
// Coordinates are written as given: callers pass points already mapped to the
// inertial frame (RigidTransform). Only owned cells are written, so the pieces
// of a partitioned grid do not overlap and a .pvtu shows each cell once.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/Types.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// One named field with a value per owned cell.
template <class T>
struct NamedCellField {
  std::string name;
  std::vector<T> values;
};

/// Cell fields to write with a grid: scalars (Float64), vectors (3 × Float64)
/// and integers (Int32, e.g. iblank), each with one value per owned cell.
/// Every .vtu also gets `global_id` (Int64, MeshTopology::cell_global_ids),
/// so that name is reserved.
class CellFields {
 public:
  /// Fields over `n_cells` cells (a mesh's n_owned_cells).
  explicit CellFields(Index n_cells);

  /// Adds a scalar field; throws std::invalid_argument on a size mismatch or
  /// an empty, reserved or duplicate name.
  void add_scalar(const std::string& name, std::vector<double> values);
  /// Adds a vector field (written with 3 components); same checks.
  void add_vector(const std::string& name, std::vector<Vec3> values);
  /// Adds an integer field; same checks.
  void add_integer(const std::string& name, std::vector<int> values);

  /// Number of cells every field covers.
  Index n_cells() const { return m_n_cells; }
  /// Scalar fields in the order added.
  const std::vector<NamedCellField<double>>& scalars() const { return m_scalars; }
  /// Vector fields in the order added.
  const std::vector<NamedCellField<Vec3>>& vectors() const { return m_vectors; }
  /// Integer fields in the order added.
  const std::vector<NamedCellField<int>>& integers() const { return m_integers; }

 private:
  void check_new(const std::string& name, std::size_t n_values) const;
  Index m_n_cells;
  std::vector<NamedCellField<double>> m_scalars;
  std::vector<NamedCellField<Vec3>> m_vectors;
  std::vector<NamedCellField<int>> m_integers;
};

/// Name of the cell field every .vtu carries with the cells' global ids.
inline constexpr const char* global_id_field = "global_id";

/// Writes the owned cells of `mesh` as a VTK unstructured grid (.vtu, zlib-
/// compressed raw appended data), atomically. `points` are the mesh's points
/// in the inertial frame (size mesh.n_points()); only points used by owned
/// cells are written, in their original order. Standard shapes become VTK
/// tetra/pyramid/wedge/hexahedron cells, polyhedra VTK_POLYHEDRON cells with
/// outward-oriented faces. Cell data: `fields`, then `global_id`.
/// Throws std::invalid_argument if sizes disagree, InputError if the file
/// cannot be written.
void write_grid_vtu(const std::filesystem::path& path, const MeshTopology& mesh,
                    const std::vector<Vec3>& points, const CellFields& fields);

/// Writes a body surface as VTK polydata (.vtp) of triangles, atomically.
/// `points` are the surface's points in the inertial frame (size
/// surface.points.size()).
void write_surface_vtp(const std::filesystem::path& path, const SurfaceMesh& surface,
                       const std::vector<Vec3>& points);

/// Writes points (e.g. the centres of orphan cells) as VTK polydata (.vtp)
/// of vertices, with integer point fields (each the size of `points`),
/// atomically. Throws std::invalid_argument if sizes disagree, InputError if
/// the file cannot be written.
void write_points_vtp(const std::filesystem::path& path, const std::vector<Vec3>& points,
                      const std::vector<std::pair<std::string, std::vector<int>>>& fields);

/// Writes the parallel index (.pvtu) of pieces written by write_grid_vtu with
/// fields laid out as `field_layout` (names, kinds and order; values unused).
/// `piece_files` are relative to the .pvtu's directory, one per rank, in rank
/// order. Written as plain XML, so unlike VTK's parallel writer it needs no
/// vtkMPIController (TOOLCHAIN.md); call it on one rank only.
void write_pvtu(const std::filesystem::path& path, const std::vector<std::string>& piece_files,
                const CellFields& field_layout);

/// A ParaView collection (.pvd): a time series of files (and parts at one
/// time, e.g. several grids), kept in insertion order.
class PvdCollection {
 public:
  /// One file of the series.
  struct Entry {
    double time = 0.0;  ///< simulated time [s]
    std::string file;   ///< relative to the .pvd's directory
    int part = 0;       ///< which dataset at this time (grid index)
  };

  /// Appends an entry; throws std::invalid_argument for a non-finite time or
  /// an empty file name.
  void add(double time, const std::string& relative_file, int part = 0);
  /// Writes the whole collection atomically, so the file is always complete
  /// however often it is rewritten during a run.
  void write(const std::filesystem::path& path) const;
  /// Reads a .pvd (ours or ParaView's), e.g. to continue a series on restart.
  /// Throws InputError naming the file and what is wrong.
  static PvdCollection read(const std::filesystem::path& path);

  /// Entries in insertion (file) order.
  const std::vector<Entry>& entries() const { return m_entries; }

 private:
  std::vector<Entry> m_entries;
};

}  // namespace oversea
