// CGAL's corefinement stays in this translation unit (a heavy include, see
// shared/TOOLCHAIN.md); nothing of it leaks to users of assembly/.
#include "assembly/SolidUnion.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <numeric>
#include <string>

#include "core/Error.hpp"

namespace oversea {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Box {
  Vec3 min, max;
  bool meets(const Box& o) const {
    return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
  }
};

Box box_of(const SurfaceMesh& s) {
  Box b{s.points.front(), s.points.front()};
  for (const Vec3& p : s.points) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

Mesh to_cgal(const SurfaceMesh& s) {
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(s.points.size());
  for (const Vec3& p : s.points)
    v.push_back(m.add_vertex(Point(p.x(), p.y(), p.z())));
  for (const auto& t : s.triangles) {
    require_input(m.add_face(v[t[0]], v[t[1]], v[t[2]]) != Mesh::null_face(),
                  "surface '" + s.name + "': a triangle is not manifold (CGAL refused to add it)");
  }
  return m;
}

void add_mesh(const Mesh& m, VolumeMoments& moments) {
  for (const auto f : m.faces()) {
    std::array<Vec3, 3> p;
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      const Point& q = m.point(v);
      p[static_cast<std::size_t>(k++)] = Vec3(q.x(), q.y(), q.z());
    }
    moments.add_triangle(p[0], p[1], p[2]);
  }
}

// Surfaces whose boxes overlap, transitively (each group is united alone).
std::vector<std::vector<std::size_t>> overlapping_groups(const std::vector<Box>& boxes) {
  std::vector<std::size_t> group(boxes.size());
  std::iota(group.begin(), group.end(), 0);
  const auto root = [&](std::size_t i) {
    while (group[i] != i)
      i = group[i] = group[group[i]];
    return i;
  };
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes[i].meets(boxes[j]))
        group[root(j)] = root(i);
  std::vector<std::vector<std::size_t>> out;
  std::vector<long> slot(boxes.size(), -1);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::size_t r = root(i);
    if (slot[r] < 0) {
      slot[r] = static_cast<long>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot[r])].push_back(i);
  }
  return out;
}

}  // namespace

VolumeMoments union_moments(const std::vector<SurfaceMesh>& surfaces, const Vec3& reference) {
  std::vector<Box> boxes;
  for (const SurfaceMesh& s : surfaces) {
    const std::string where = "surface '" + s.name + "': ";
    require_input(!s.triangles.empty(), where + "has no triangles");
    require_input(s.is_closed_and_oriented(),
                  where +
                      "is not closed and consistently oriented, so the solid it bounds is "
                      "undefined");
    require_input(s.enclosed_volume() > 0,
                  where + "encloses a negative volume: its triangles face inwards");
    boxes.push_back(box_of(s));
  }
  VolumeMoments total(reference);
  for (const std::vector<std::size_t>& group : overlapping_groups(boxes)) {
    if (group.size() == 1) {
      // Nothing overlaps it: the surface as it is (exact, no corefinement).
      const SurfaceMesh& s = surfaces[group.front()];
      for (const auto& t : s.triangles)
        total.add_triangle(s.points[t[0]], s.points[t[1]], s.points[t[2]]);
      continue;
    }
    Mesh united;
    std::string names;
    for (const std::size_t i : group) {
      const SurfaceMesh& s = surfaces[i];
      Mesh m = to_cgal(s);
      // Corefinement assumes each input bounds a volume without
      // self-intersections; it would fail or give garbage otherwise.
      require_input(!PMP::does_self_intersect(m),
                    "surface '" + s.name +
                        "' intersects itself, so the solid it bounds is "
                        "undefined");
      if (names.empty()) {
        united = std::move(m);
        names = "'" + s.name + "'";
        continue;
      }
      require_input(PMP::corefine_and_compute_union(united, m, united),
                    "the union of surfaces " + names + " and '" + s.name +
                        "' is not a closed manifold solid (do they touch along an edge or at a "
                        "point only?)");
      names += ", '" + s.name + "'";
    }
    add_mesh(united, total);
  }
  return total;
}

}  // namespace oversea
