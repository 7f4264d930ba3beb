#pragma once
// The solid a body occupies, for hole cutting (and later wall distance and
// clearance): its closed surface triangulation with a search tree built once.
// Everything is in the reference frame of the grid that carries the body; a
// moving body is queried by mapping points into that frame with the inverse
// RigidTransform, so the tree never needs rebuilding (bodies move rigidly).
//
// The CGAL types stay inside BodySolid.cpp (pointer to implementation), so no
// CGAL header leaks to users of assembly/.

#include <memory>

#include "core/Types.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// Point-in-solid and closest-point queries against one closed body surface.
/// Immutable after construction; queries are const but not thread-safe.
class BodySolid {
 public:
  /// Builds the search tree. Throws InputError naming the surface if it is
  /// empty or not closed and consistently oriented (inside would be undefined).
  explicit BodySolid(SurfaceMesh surface);
  ~BodySolid();
  BodySolid(const BodySolid&) = delete;
  BodySolid& operator=(const BodySolid&) = delete;

  /// True when `point` (body frame) lies inside the solid or on its surface.
  /// Exact predicates decide, so points 1e-9 from the triangulation come out on
  /// the right side.
  bool contains(const Vec3& point) const;
  /// Closest point of the surface to `point` (body frame).
  Vec3 closest_point(const Vec3& point) const;
  /// Lower corner of the surface's axis-aligned bounding box (body frame).
  const Vec3& box_min() const { return m_box_min; }
  /// Upper corner of the surface's axis-aligned bounding box (body frame).
  const Vec3& box_max() const { return m_box_max; }
  /// The surface this solid was built from.
  const SurfaceMesh& surface() const { return m_surface; }

 private:
  struct Impl;
  SurfaceMesh m_surface;
  Vec3 m_box_min, m_box_max;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace oversea
