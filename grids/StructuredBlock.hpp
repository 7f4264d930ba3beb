#pragma once
// One block of a structured multi-block grid as Plot3D stores it: a lattice of
// ni × nj × nk points, i running fastest.

#include <array>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// A structured block of points [m]; dims are point counts, not cell counts.
struct StructuredBlock {
  std::array<Index, 3> dims{0, 0, 0};
  /// ni·nj·nk points, point (i, j, k) at i + ni·(j + nj·k).
  std::vector<Vec3> points;

  Index n_points() const { return dims[0] * dims[1] * dims[2]; }
  /// Position of point (i, j, k) in `points` (0-based indices).
  Index index(Index i, Index j, Index k) const { return i + dims[0] * (j + dims[1] * k); }
};

}  // namespace oversea
