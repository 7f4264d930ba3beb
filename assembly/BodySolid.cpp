// The only translation unit of assembly/ that includes CGAL's AABB tree (it
// costs ≈17 s and 1 GB to compile; see shared/TOOLCHAIN.md).
#include "assembly/BodySolid.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "core/Error.hpp"

namespace oversea {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;

Point to_point(const Vec3& p) {
  return Point(p.x(), p.y(), p.z());
}

}  // namespace

struct BodySolid::Impl {
  Mesh mesh;
  Tree tree;
  std::unique_ptr<Side> side;  // shares `tree`, so it must be destroyed first
};

BodySolid::BodySolid(SurfaceMesh surface) : m_surface(std::move(surface)) {
  const std::string where = "body surface '" + m_surface.name + "': ";
  require_input(!m_surface.triangles.empty(), where + "has no triangles");
  require_input(m_surface.is_closed_and_oriented(),
                where + "is not closed and consistently oriented, so its inside is undefined");
  m_impl = std::make_unique<Impl>();
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(m_surface.points.size());
  m_box_min = m_box_max = m_surface.points.front();
  for (const Vec3& p : m_surface.points) {
    vertices.push_back(m_impl->mesh.add_vertex(to_point(p)));
    m_box_min = m_box_min.cwiseMin(p);
    m_box_max = m_box_max.cwiseMax(p);
  }
  for (const auto& t : m_surface.triangles) {
    const auto face = m_impl->mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    require_input(face != Mesh::null_face(),
                  where + "triangle is not manifold (CGAL refused to add it)");
  }
  m_impl->tree.rebuild(faces(m_impl->mesh).first, faces(m_impl->mesh).second, m_impl->mesh);
  m_impl->tree.accelerate_distance_queries();
  m_impl->side = std::make_unique<Side>(m_impl->tree);
}

BodySolid::~BodySolid() = default;

bool BodySolid::contains(const Vec3& point) const {
  if ((point.array() < m_box_min.array()).any() || (point.array() > m_box_max.array()).any())
    return false;
  return (*m_impl->side)(to_point(point)) != CGAL::ON_UNBOUNDED_SIDE;
}

Vec3 BodySolid::closest_point(const Vec3& point) const {
  const Point q = m_impl->tree.closest_point(to_point(point));
  return Vec3(q.x(), q.y(), q.z());
}

}  // namespace oversea
