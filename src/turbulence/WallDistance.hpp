#pragma once
// Distance from every local cell centre to the nearest wall face of any
// grid on any rank: the d of the SST blending functions. The wall faces are
// split into triangles, gathered from every rank and searched with a tree
// (assembly/SurfaceDistance), so a cell finds the nearest wall even when it
// belongs to another grid or rank.
//
// Moving grids (issue 6): the grids move rigidly, so each grid's walls keep
// their shape in the frame the grid had at t = 0. MovingWallDistance
// gathers them once and measures a cell against the walls of a body (the
// zones that have bitwise the same displacement D from t = 0: a body's
// grids, or the grids that stay) at x' = D⁻¹ x, in one tree of that body's
// walls placed as at t = 0: no gathering while the grids move, and a tree
// is built only when the zones that move together change. A cell whose own
// zone moves with those walls is where it was relative to them, and keeps
// its distance of t = 0 without a search.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "core/Communicator.hpp"
#include "fv/FvGeometry.hpp"
#include "mesh/Mesh.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {

class SurfaceDistance;

/// Wall distance of every local cell (owned and ghost) [m]. `points` are
/// the local mesh's points in the frame of `geometry`'s cell centres;
/// `wall_patches` the indices of the wall patches. Only owned cells' faces
/// are taken (ghosts' faces are another rank's). Throws InputError when no
/// rank has a wall face. Collective.
std::vector<Real> wall_distance(const MeshTopology& topology, const std::vector<Vec3>& points,
                                const FvGeometry& geometry, const std::vector<Index>& wall_patches,
                                const Communicator& comm);

/// The wall distance of a mesh whose zones (component grids) move rigidly,
/// each by its own displacement from t = 0.
class MovingWallDistance {
 public:
  /// `points` and `centres` (every local cell's, owned and ghost) are where
  /// they were at t = 0, in one frame; `zone` gives every local cell's zone
  /// (0 … n_zones − 1; empty: all zone 0), `wall_patches` the wall patches.
  /// Throws InputError when no rank has a wall face. Collective.
  MovingWallDistance(const MeshTopology& topology, const std::vector<Vec3>& points,
                     const std::vector<Vec3>& centres, const std::vector<std::int32_t>& zone,
                     std::int32_t n_zones, const std::vector<Index>& wall_patches,
                     const Communicator& comm);
  ~MovingWallDistance();
  MovingWallDistance(const MovingWallDistance&) = delete;
  MovingWallDistance& operator=(const MovingWallDistance&) = delete;

  /// Every local cell's distance at t = 0 [m].
  std::vector<Real> initial() const;
  /// Every owned cell's distance [m] with the cells' centres where they are
  /// now (`centres`, every local cell's) and each zone displaced by
  /// `displacement[z]` from t = 0 (identity for a zone that stays). Ghosts
  /// are another rank's owned cells, and moving grids make many (every cell
  /// a free body can reach): their entries are left infinite, for the
  /// caller's halo exchange. Not collective: every rank holds all the walls.
  std::vector<Real> distance(const std::vector<Vec3>& centres,
                             const std::vector<RigidTransform>& displacement) const;
  /// Point-to-wall searches the last distance() made (cells times zones it
  /// had to search; the others kept their t = 0 distance).
  std::int64_t last_searches() const { return m_last_searches; }

 private:
  Index m_n_owned = 0;
  std::vector<std::int32_t> m_zone;        // per local cell
  std::vector<std::int32_t> m_wall_zones;  // zones with walls on some rank
  // Per wall zone: its triangles' corners as at t = 0, and every cell's
  // distance to them then.
  std::vector<std::vector<Vec3>> m_corners;
  std::vector<std::vector<Real>> m_initial;
  // Search trees of the walls of zones that move together (indices into
  // m_wall_zones, ascending), as at t = 0; built when a set first occurs.
  mutable std::map<std::vector<std::size_t>, std::unique_ptr<SurfaceDistance>> m_trees;
  mutable std::int64_t m_last_searches = 0;

  const SurfaceDistance& tree(const std::vector<std::size_t>& wall_zones) const;
};

}  // namespace oversea
