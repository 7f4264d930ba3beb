#pragma once
// Input descriptor of overset assembly: one component grid as it stands at
// this update (TIOGA's lesson: one descriptor instead of a long argument list).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assembly/BodySolid.hpp"
#include "assembly/CellLocator.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {

/// One component grid: mesh and geometry in its reference frame, its current
/// placement, its body and the roles of its patches. The mesh and geometry are
/// not owned and must outlive the descriptor; the locator and body are built
/// once (make_overset_grid) and shared by copies, since grids move rigidly.
struct OversetGrid {
  std::string name;
  const MeshTopology* topology = nullptr;  ///< whole grid (not a rank's part)
  const MeshGeometry* geometry = nullptr;  ///< in the grid's reference frame
  RigidTransform transform;                ///< reference frame → inertial, now
  /// The body this grid carries (in the grid's frame, moving with it), or null.
  /// It cuts holes in every grid, this one included (a sail grid rooted inside
  /// the hull, say).
  std::shared_ptr<const BodySolid> body;
  /// Overrides cell size when choosing which grid solves an overlap: the
  /// higher priority wins; grids without one count as priority 0.
  std::optional<int> priority;
  /// Outer boundary patches whose adjacent cells are receptors.
  std::vector<std::string> overset_patches;
  /// Wall patches (on this grid's body); kept for wall distance and clearance.
  std::vector<std::string> wall_patches;
  /// Cell search structure over `topology` in the reference frame.
  std::shared_ptr<const CellLocator> locator;
};

/// A descriptor with its cell locator (and body solid, when `body_surface` is
/// given) built; set transform, priority and patches afterwards. Throws
/// InputError naming the grid if the geometry does not match the topology.
OversetGrid make_overset_grid(std::string name, const MeshTopology& topology,
                              const MeshGeometry& geometry,
                              const SurfaceMesh* body_surface = nullptr);

}  // namespace oversea
