#pragma once
// The 3-D overset configuration of the assembly benchmark (issue 4): a
// submarine-like spheroid hull with a sail, and a sphere below its tail, each
// in a body-fitted grid, over a stretched Cartesian background. Every count
// scales with one linear resolution factor, so the same configuration serves
// the ≥ 1 M-cell benchmark and a ~50 k-cell smoke test.
//
// Frame: x from nose to tail (nose at x = −2), z down (oversea's body
// convention), so the sail stands at negative z. The sail grid reaches into
// the hull, whose body cuts holes in it, and the sail cuts holes in the hull
// grid; the sphere grid overlaps the hull grid. By default no two bodies
// touch: a sail rooted in the hull (SailRoot::junction) makes a wing–body
// junction, where two grids' cells each have their centres inside the other
// body, and today's assembly (no collar grid) leaves orphans there.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BenchResolution.hpp"
#include "core/Types.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea::bench {

/// Where the sail meets the hull.
enum class SailRoot {
  gap,      ///< 0.05 m clear of the hull: every cell finds a donor
  junction  ///< rooted 0.1 m inside the hull: a true junction (orphans today)
};

/// Which rigid body moves a grid.
enum class RigidBody { none, hull, sphere };

/// One component grid of the configuration, in its reference frame.
struct BenchGrid {
  std::string name;
  MeshTopology topology;
  MeshGeometry geometry;
  std::optional<SurfaceMesh> body_surface;  ///< the body this grid wraps, if any
  RigidTransform placement;                 ///< reference frame → inertial at the start
  std::vector<std::string> overset_patches;
  std::vector<std::string> wall_patches;
  RigidBody moved_by = RigidBody::none;
};

/// The grids (at stable addresses, since OversetGrid points into them) and
/// the facts the motion needs.
struct BenchConfiguration {
  BenchResolution resolution;
  std::vector<std::unique_ptr<BenchGrid>> grids;
  Real background_spacing = 0;  ///< background cell size along x [m]
  Vec3 hull_centre;             ///< rotation centre of hull and sail (inertial) [m]
  Vec3 sphere_centre;           ///< rotation centre of the sphere (inertial) [m]

  /// Cells of all grids together.
  Index n_cells() const;
};

/// Generates every grid and its geometry. Throws InputError (from the
/// generators) if a count is too small to make a valid grid.
BenchConfiguration make_bench_configuration(const BenchResolution& resolution, SailRoot root);

}  // namespace oversea::bench
