#pragma once
// What every grid generator returns: the volume mesh, the body's closed surface
// triangulation when the grid is body-fitted, and notes on the choices the
// generator made (for the log and for `oversea mesh`).

#include <optional>
#include <string>
#include <vector>

#include "mesh/Mesh.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// A generated component grid, in its own reference frame.
struct GeneratedGrid {
  /// The volume mesh (cells in VTK vertex order, positive volumes).
  MeshTopology topology;
  /// Closed, outward-oriented triangulation of the body the grid wraps; empty
  /// for background grids. It passes through the wall patch's points (plus
  /// centres of end caps where the wall has none).
  std::optional<SurfaceMesh> body_surface;
  /// Human-readable facts the generator chose, one per entry, e.g.
  /// "radial growth ratio 1.1183 (requested <= 1.12), 37 layers, first cell 0.005 m".
  std::vector<std::string> notes;
};

}  // namespace oversea
