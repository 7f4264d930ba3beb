#include "assembly/PointInCell.hpp"

#include <cmath>

namespace oversea {
namespace {

// Barycentric test of p in the tetrahedron (a, b, c, d) by Cramer's rule; flat
// tetrahedra (zero volume) hold no point.
bool in_tetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p,
                    Real tolerance) {
  const Vec3 e1 = b - a, e2 = c - a, e3 = d - a, q = p - a;
  const Real det = e1.dot(e2.cross(e3));
  const Real scale = e1.norm() * e2.norm() * e3.norm();
  if (!(std::abs(det) > 1e-14 * scale))
    return false;
  const Real inv = 1.0 / det;
  const Real l1 = q.dot(e2.cross(e3)) * inv;
  const Real l2 = e1.dot(q.cross(e3)) * inv;
  const Real l3 = e1.dot(e2.cross(q)) * inv;
  return l1 >= -tolerance && l2 >= -tolerance && l3 >= -tolerance && l1 + l2 + l3 <= 1 + tolerance;
}

}  // namespace

bool point_in_cell(const MeshTopology& t, const MeshGeometry& g, Index cell, const Vec3& point,
                   Real tolerance) {
  const Vec3& centre = g.cell_centre[cell];
  for (Index i = t.cell_face_offsets[cell]; i < t.cell_face_offsets[cell + 1]; ++i) {
    const Index f = t.cell_faces[i];
    const Index begin = t.face_vertex_offsets[f], end = t.face_vertex_offsets[f + 1];
    const Vec3& fc = g.face_centre[f];
    for (Index k = begin; k < end; ++k) {
      const Index next = k + 1 == end ? begin : k + 1;
      if (in_tetrahedron(centre, fc, t.points[t.face_vertices[k]], t.points[t.face_vertices[next]],
                         point, tolerance))
        return true;
    }
  }
  return false;
}

}  // namespace oversea
