#include "assembly/SurfaceDistance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"

namespace oversea {
namespace {

struct Triangle {
  Vec3 a, b, c;
};

// Squared distance from p to triangle t, by the Voronoi regions of its
// corners, edges and face (Ericson, Real-Time Collision Detection, 2005,
// sec. 5.1.5): each region is decided by the signs of dot products, so a
// query needs no square root and no division outside the face region.
Real squared_distance(const Vec3& p, const Triangle& t) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return ap.squaredNorm();  // corner a
  const Vec3 bp = p - t.b;
  const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return bp.squaredNorm();  // corner b
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return (ap - d1 / (d1 - d3) * ab).squaredNorm();  // edge ab
  const Vec3 cp = p - t.c;
  const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return cp.squaredNorm();  // corner c
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return (ap - d2 / (d2 - d6) * ac).squaredNorm();  // edge ac
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b)).squaredNorm();  // edge bc
  const Real scale = 1 / (va + vb + vc);
  return (ap - vb * scale * ab - vc * scale * ac).squaredNorm();  // the face
}

// Squared distance from p to the box [lo, hi] (zero inside).
Real squared_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

// A triangle whose area is lost in the round-off of its edges has no
// normal: its corners and edges are those of its neighbours anyway.
bool degenerate(const Triangle& t) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a;
  const Real edge = std::max({ab.squaredNorm(), ac.squaredNorm(), (t.c - t.b).squaredNorm()});
  return !(ab.cross(ac).squaredNorm() > 1e-28 * edge * edge);
}

constexpr std::size_t leaf_size = 4;

}  // namespace

// A bounding-volume hierarchy: boxes split at the median of the triangles'
// centroids along the box's longest side, leaves of a few triangles. A query
// goes down the nearer child first and skips every box farther than the
// nearest triangle found so far, so it is exact (the nearest triangle is
// never in a skipped box) and typically visits a few dozen triangles.
struct SurfaceDistance::Impl {
  struct Node {
    Vec3 lo, hi;
    std::size_t first = 0, count = 0;  // leaf: its triangles
    std::size_t left = 0, right = 0;   // otherwise: its children
  };
  std::vector<Triangle> triangles;  // in leaf order
  std::vector<Node> nodes;          // nodes[0] is the root

  std::size_t build(std::size_t first, std::size_t count, std::vector<Vec3>& centroid) {
    Node node;
    node.lo = Vec3::Constant(std::numeric_limits<Real>::max());
    node.hi = Vec3::Constant(std::numeric_limits<Real>::lowest());
    Vec3 clo = node.lo, chi = node.hi;
    for (std::size_t k = first; k < first + count; ++k) {
      for (const Vec3* v : {&triangles[k].a, &triangles[k].b, &triangles[k].c}) {
        node.lo = node.lo.cwiseMin(*v);
        node.hi = node.hi.cwiseMax(*v);
      }
      clo = clo.cwiseMin(centroid[k]);
      chi = chi.cwiseMax(centroid[k]);
    }
    const std::size_t index = nodes.size();
    nodes.push_back(node);
    if (count <= leaf_size) {
      nodes[index].first = first;
      nodes[index].count = count;
      return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    // Reorder the triangles (and their centroids) about the median.
    std::vector<std::size_t> order(count);
    for (std::size_t k = 0; k < count; ++k)
      order[k] = first + k;
    const std::size_t half = count / 2;
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(half), order.end(),
                     [&](std::size_t i, std::size_t j) {
                       return centroid[i][axis] < centroid[j][axis] ||
                              (centroid[i][axis] == centroid[j][axis] && i < j);
                     });
    std::vector<Triangle> t(count);
    std::vector<Vec3> c(count);
    for (std::size_t k = 0; k < count; ++k) {
      t[k] = triangles[order[k]];
      c[k] = centroid[order[k]];
    }
    std::copy(t.begin(), t.end(), triangles.begin() + static_cast<std::ptrdiff_t>(first));
    std::copy(c.begin(), c.end(), centroid.begin() + static_cast<std::ptrdiff_t>(first));
    const std::size_t left = build(first, half, centroid);
    const std::size_t right = build(first + half, count - half, centroid);
    nodes[index].left = left;
    nodes[index].right = right;
    return index;
  }

  Real squared_distance_to(const Vec3& p) const {
    Real best = std::numeric_limits<Real>::infinity();
    std::array<std::size_t, 128> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes[stack[--top]];
      if (squared_distance(p, node.lo, node.hi) >= best)
        continue;
      if (node.count > 0) {
        for (std::size_t k = node.first; k < node.first + node.count; ++k)
          best = std::min(best, squared_distance(p, triangles[k]));
        continue;
      }
      // The nearer child on top, so it is searched first.
      const Node &l = nodes[node.left], &r = nodes[node.right];
      const bool left_first = squared_distance(p, l.lo, l.hi) <= squared_distance(p, r.lo, r.hi);
      stack[top++] = left_first ? node.right : node.left;
      stack[top++] = left_first ? node.left : node.right;
    }
    return best;
  }
};

SurfaceDistance::SurfaceDistance(const std::vector<Vec3>& corners) : m_impl(new Impl) {
  require_input(!corners.empty() && corners.size() % 3 == 0,
                "wall distance: " + std::to_string(corners.size()) +
                    " triangle corners given, expected a positive multiple of three (no wall "
                    "patch in the case?)");
  m_impl->triangles.reserve(corners.size() / 3);
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    const Triangle t{corners[k], corners[k + 1], corners[k + 2]};
    if (!degenerate(t))
      m_impl->triangles.push_back(t);
  }
  require_input(!m_impl->triangles.empty(), "wall distance: every wall triangle is degenerate");
  std::vector<Vec3> centroid;
  centroid.reserve(m_impl->triangles.size());
  for (const Triangle& t : m_impl->triangles)
    centroid.push_back((t.a + t.b + t.c) / 3.0);
  // Median splits halve the count: the depth is log2 of it, far below the
  // query stack's 128 entries (two per level).
  m_impl->build(0, m_impl->triangles.size(), centroid);
}

SurfaceDistance::~SurfaceDistance() = default;

Real SurfaceDistance::distance(const Vec3& point) const {
  return std::sqrt(m_impl->squared_distance_to(point));
}

}  // namespace oversea
