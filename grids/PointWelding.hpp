#pragma once
// Welding of points that coincide within a tolerance. Structured blocks store
// the points of a shared interface once per block, and MeshBuilder matches
// faces by vertex indices, so coincident points must become one before the
// blocks' cells can share faces.

#include <span>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// Points after welding, and where each input point went.
struct WeldedPoints {
  std::vector<Vec3> points;     ///< distinct points, in order of first appearance
  std::vector<Index> index_of;  ///< for every input point, its index in `points`
};

/// Merges every point into the first earlier point within `tolerance` [m]
/// of it (finite points; tolerance > 1e-15 of their extent), by a hash grid of cell size
/// `tolerance`: O(n) for points that are either coincident or much further apart than the
/// tolerance, as grid points are. A point keeps its own coordinates when it starts a new one.
WeldedPoints weld_points(std::span<const Vec3> points, Real tolerance);

}  // namespace oversea
