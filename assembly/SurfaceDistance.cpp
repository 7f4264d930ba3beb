// Includes CGAL's AABB tree: keep it the only thing this file does (the
// header costs ≈17 s and 1 GB to compile; shared/TOOLCHAIN.md).
#include "assembly/SurfaceDistance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace oversea {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point to_point(const Vec3& p) {
  return Point(p.x(), p.y(), p.z());
}

}  // namespace

struct SurfaceDistance::Impl {
  std::vector<Triangle> triangles;  // the tree points into these
  Tree tree;
};

SurfaceDistance::SurfaceDistance(const std::vector<Vec3>& corners) : m_impl(new Impl) {
  require_input(!corners.empty() && corners.size() % 3 == 0,
                "wall distance: " + std::to_string(corners.size()) +
                    " triangle corners given, expected a positive multiple of three (no wall "
                    "patch in the case?)");
  m_impl->triangles.reserve(corners.size() / 3);
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    const Triangle t(to_point(corners[k]), to_point(corners[k + 1]), to_point(corners[k + 2]));
    if (!t.is_degenerate())
      m_impl->triangles.push_back(t);
  }
  require_input(!m_impl->triangles.empty(), "wall distance: every wall triangle is degenerate");
  m_impl->tree.insert(m_impl->triangles.begin(), m_impl->triangles.end());
  m_impl->tree.accelerate_distance_queries();
}

SurfaceDistance::~SurfaceDistance() = default;

Real SurfaceDistance::distance(const Vec3& point) const {
  return std::sqrt(CGAL::to_double(m_impl->tree.squared_distance(to_point(point))));
}

}  // namespace oversea
