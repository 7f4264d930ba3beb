#include "mesh/SurfaceMesh.hpp"

#include <map>

namespace oversea {

Real SurfaceMesh::enclosed_volume() const {
  Real v = 0;
  for (const auto& t : triangles) {
    v += points[t[0]].dot(points[t[1]].cross(points[t[2]])) / 6.0;
  }
  return v;
}

Vec3 SurfaceMesh::enclosed_centroid() const {
  return enclosed_moments().centroid();
}

VolumeMoments SurfaceMesh::enclosed_moments() const {
  // Tetrahedra from a point of the surface, which keeps round-off at the
  // body's size rather than its distance from the origin.
  VolumeMoments m(points.empty() ? Vec3::Zero() : points.front());
  for (const auto& t : triangles)
    m.add_triangle(points[t[0]], points[t[1]], points[t[2]]);
  return m;
}

Real SurfaceMesh::area() const {
  Real a = 0;
  for (const auto& t : triangles) {
    a += 0.5 * (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm();
  }
  return a;
}

bool SurfaceMesh::is_closed_and_oriented() const {
  // Each directed edge must appear once, and its reverse once.
  std::map<std::pair<Index, Index>, int> directed;
  for (const auto& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      if (++directed[{t[i], t[(i + 1) % 3]}] > 1)
        return false;
    }
  }
  for (const auto& [edge, n] : directed) {
    if (!directed.count({edge.second, edge.first}))
      return false;
  }
  return !triangles.empty();
}

}  // namespace oversea
