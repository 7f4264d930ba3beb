#pragma once
// Closed triangulated surface of a body: what assembly uses for hole cutting,
// wall distance and clearance. Triangles are oriented with normals pointing out
// of the body (into the fluid).

#include <array>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "mesh/VolumeMoments.hpp"

namespace oversea {

/// A body's surface triangulation in the grid's reference frame.
struct SurfaceMesh {
  std::string name;
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;  ///< counter-clockwise seen from outside

  /// Enclosed volume by the divergence theorem (positive when outward) [m³].
  Real enclosed_volume() const;
  /// Centroid of the enclosed volume (the centre of buoyancy of a hull) [m].
  Vec3 enclosed_centroid() const;
  /// Volume, first and second moments of the enclosed volume (exact for the
  /// polyhedron), about the first point (round-off at the body's size).
  VolumeMoments enclosed_moments() const;
  /// Inertia tensor of the enclosed volume per unit density about its
  /// centroid [m⁵], in this surface's frame (multiply by ρ for kg m²).
  Mat3 enclosed_inertia() const { return enclosed_moments().inertia_about_centroid(); }
  /// Total area [m²].
  Real area() const;
  /// True when every edge is shared by exactly two triangles with opposite
  /// directions (closed, consistently oriented, manifold).
  bool is_closed_and_oriented() const;
};

}  // namespace oversea
