#pragma once
// Distance from points to a set of triangles that need not close a solid (a
// flat plate, the wall patches of several grids): the wall distance of the
// turbulence models, which moving grids ask for at every move of a body, so
// it is a lean bounding-volume hierarchy of its own (a CGAL AABB tree took
// 5-12 us a query on a submarine's walls).

#include <memory>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// Nearest-distance queries against a fixed set of triangles.
class SurfaceDistance {
 public:
  /// `corners` holds three points per triangle. Throws InputError if it is
  /// empty or not a multiple of three.
  explicit SurfaceDistance(const std::vector<Vec3>& corners);
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  /// Distance from `point` to the nearest triangle [m].
  Real distance(const Vec3& point) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace oversea
