#pragma once
// Rigid transform x' = R x + t of a grid from its reference frame to the
// inertial frame. Geometry transforms exactly (volumes unchanged, centroids and
// area vectors rotated), so moving a grid never recomputes its geometry.

#include "core/Types.hpp"
#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// Rotation (unit quaternion) followed by translation.
struct RigidTransform {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Vec3 translation = Vec3::Zero();

  /// Maps a point of the reference frame to the inertial frame.
  Vec3 apply_to_point(const Vec3& x) const { return rotation * x + translation; }
  /// Maps a direction (or area vector) of the reference frame.
  Vec3 apply_to_vector(const Vec3& v) const { return rotation * v; }
  /// The transform that undoes this one.
  RigidTransform inverse() const;
  /// Composition: (a * b)(x) = a(b(x)).
  friend RigidTransform operator*(const RigidTransform& a, const RigidTransform& b);

  /// From yaw ψ, pitch θ, roll φ [rad] applied in that order (z, y, x axes;
  /// the seed's convention, ch. 2.1) and a translation [m].
  static RigidTransform from_euler(Real yaw, Real pitch, Real roll, const Vec3& translation);
};

/// Geometry of the transformed grid: `reference` mapped by `transform`.
MeshGeometry transform_geometry(const MeshGeometry& reference, const RigidTransform& transform);

/// Points of the transformed grid.
std::vector<Vec3> transform_points(const std::vector<Vec3>& points,
                                   const RigidTransform& transform);

}  // namespace oversea
