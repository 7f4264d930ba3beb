#pragma once
// Closed triangulated surface of a body: what assembly uses for hole cutting,
// wall distance and clearance. Triangles are oriented with normals pointing out
// of the body (into the fluid).

#include <array>
#include <string>
#include <vector>

#include "core/Types.hpp"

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
  /// Total area [m²].
  Real area() const;
  /// True when every edge is shared by exactly two triangles with opposite
  /// directions (closed, consistently oriented, manifold).
  bool is_closed_and_oriented() const;
};

}  // namespace oversea
