#include "grids/PolarGrid.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "core/Error.hpp"
#include "mesh/MeshBuilder.hpp"

namespace oversea {
namespace {

// The three edges leaving each corner of a VTK hexahedron and wedge, ordered
// so that their triple product is the corner's (positive) volume. A fold's
// end cells have two faces in one plane, so a flat corner (zero to
// round-off) is allowed; an inverted one is not.
constexpr std::array<std::array<int, 4>, 8> k_hex_corners = {{{0, 1, 3, 4},
                                                              {1, 2, 0, 5},
                                                              {2, 3, 1, 6},
                                                              {3, 0, 2, 7},
                                                              {4, 7, 5, 0},
                                                              {5, 4, 6, 1},
                                                              {6, 5, 7, 2},
                                                              {7, 6, 4, 3}}};
constexpr std::array<std::array<int, 4>, 6> k_wedge_corners = {
    {{0, 2, 1, 3}, {1, 0, 2, 4}, {2, 1, 0, 5}, {3, 4, 5, 0}, {4, 5, 3, 1}, {5, 3, 4, 2}}};

template <std::size_t N, std::size_t C>
bool corners_not_inverted(const std::array<Index, N>& v, const std::vector<Vec3>& points,
                          const std::array<std::array<int, 4>, C>& corners) {
  for (const auto& c : corners) {
    const Vec3& o = points[v[c[0]]];
    const Vec3 a = points[v[c[1]]] - o, b = points[v[c[2]]] - o, e = points[v[c[3]]] - o;
    if (!(a.cross(b).dot(e) >= -1e-10 * a.norm() * b.norm() * e.norm()))
      return false;
  }
  return true;
}

class Numbering {
 public:
  explicit Numbering(const PolarGridLayout& l)
      : m_l(l),
        m_ring(l.closed_ring ? l.n_around : l.n_around + 1),
        m_first(end_points(l.first_end)),
        m_last(end_points(l.last_end)),
        m_per_layer(m_first + m_last + (l.n_axial - 1) * m_ring) {}

  Index per_layer() const { return m_per_layer; }
  Index ring() const { return m_ring; }
  /// Distinct points of station i in a layer.
  Index station_points(Index i) const {
    return i == 0 ? m_first : i == m_l.n_axial ? m_last : m_ring;
  }

  Index operator()(Index i, Index j, Index k) const {
    const Index base = j * m_per_layer;
    if (i == 0)
      return base + end_index(m_l.first_end, k);
    if (i == m_l.n_axial)
      return base + m_first + (m_l.n_axial - 1) * m_ring + end_index(m_l.last_end, k);
    return base + m_first + (i - 1) * m_ring + (m_l.closed_ring ? k % m_l.n_around : k);
  }

 private:
  // A fold identifies k with n_around − k on a closed ring; an open ring is
  // the half on one side of the fold, whose end is a ring in the fold's plane.
  Index end_points(PolarEnd end) const {
    if (end == PolarEnd::pole)
      return 1;
    return m_l.closed_ring ? m_l.n_around / 2 + 1 : m_l.n_around + 1;
  }
  Index end_index(PolarEnd end, Index k) const {
    if (end == PolarEnd::pole)
      return 0;
    if (!m_l.closed_ring)
      return k;
    const Index wrapped = k % m_l.n_around;
    return std::min(wrapped, m_l.n_around - wrapped);
  }

  const PolarGridLayout& m_l;
  Index m_ring, m_first, m_last, m_per_layer;
};

bool is_pole(const PolarGridLayout& l, Index i) {
  return (i == 0 && l.first_end == PolarEnd::pole) ||
         (i == l.n_axial && l.last_end == PolarEnd::pole);
}

void check_layout(const PolarGridLayout& l) {
  const bool folds = l.first_end == PolarEnd::fold || l.last_end == PolarEnd::fold;
  if (l.n_axial < 2 || l.n_around < (l.closed_ring ? 3 : 1) ||
      (folds && l.closed_ring && l.n_around % 2 != 0))
    throw std::logic_error("polar grid: too few cells, or a fold on an odd ring");
}

}  // namespace

MeshTopology build_polar_grid(const PolarGridLayout& l, const PolarPoint& point,
                              const std::string& grid_name, const std::string& where) {
  check_layout(l);
  if (l.n_radial < 1)
    throw std::logic_error("build_polar_grid: no layers");
  const Numbering node(l);
  MeshBuilder builder;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>((l.n_radial + 1) * node.per_layer()));
  for (Index j = 0; j <= l.n_radial; ++j) {
    for (Index i = 0; i <= l.n_axial; ++i) {
      for (Index k = 0; k < node.station_points(i); ++k)
        points.push_back(point(i, j, k));
    }
  }
  for (const Vec3& p : points)
    builder.add_point(p);

  auto folded = [&](Index i, Index j, Index k, const Vec3& centre) {
    std::ostringstream m;
    m << where << "the cell at station " << i << " of " << l.n_axial << ", layer " << j << " of "
      << l.n_radial << ", around " << k << " of " << l.n_around << " (centre (" << centre.x()
      << ", " << centre.y() << ", " << centre.z()
      << ") m) folds: the wall-normal layers cross there; reduce outer_distance or refine "
      << "along the body";
    throw InputError(m.str());
  };

  for (Index j = 0; j < l.n_radial; ++j) {
    for (Index i = 0; i < l.n_axial; ++i) {
      for (Index k = 0; k < l.n_around; ++k) {
        if (is_pole(l, i) || is_pole(l, i + 1)) {
          const Index pole = i == 0 ? 0 : l.n_axial;
          const Index ring = i == 0 ? 1 : i;
          // The wedge's first triangle must face away from the second; the
          // ring's order around the axis flips between the two poles.
          const Index a = i == 0 ? k : k + 1, b = i == 0 ? k + 1 : k;
          const std::array<Index, 6> v = {node(pole, j, 0),     node(ring, j, a),
                                          node(ring, j, b),     node(pole, j + 1, 0),
                                          node(ring, j + 1, a), node(ring, j + 1, b)};
          if (!corners_not_inverted(v, points, k_wedge_corners))
            folded(i, j, k, (points[v[0]] + points[v[1]] + points[v[2]] + points[v[4]]) / 4);
          builder.add_cell(CellShape::prism, v);
        } else {
          const std::array<Index, 8> v = {node(i, j, k),
                                          node(i + 1, j, k),
                                          node(i + 1, j + 1, k),
                                          node(i, j + 1, k),
                                          node(i, j, k + 1),
                                          node(i + 1, j, k + 1),
                                          node(i + 1, j + 1, k + 1),
                                          node(i, j + 1, k + 1)};
          if (!corners_not_inverted(v, points, k_hex_corners))
            folded(i, j, k, (points[v[0]] + points[v[6]]) / 2);
          builder.add_cell(CellShape::hexahedron, v);
        }
      }
    }
  }

  builder.declare_patch("wall");
  builder.declare_patch("outer");
  for (Index side = 0; side < 2; ++side) {
    const Index j = side == 0 ? 0 : l.n_radial;
    const std::string patch = side == 0 ? "wall" : "outer";
    for (Index i = 0; i < l.n_axial; ++i) {
      for (Index k = 0; k < l.n_around; ++k) {
        if (is_pole(l, i)) {
          const std::array<Index, 3> f = {node(0, j, 0), node(1, j, k), node(1, j, k + 1)};
          builder.add_boundary_face(f, patch);
        } else if (is_pole(l, i + 1)) {
          const std::array<Index, 3> f = {node(i, j, k), node(l.n_axial, j, 0), node(i, j, k + 1)};
          builder.add_boundary_face(f, patch);
        } else {
          const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1),
                                          node(i, j, k + 1)};
          builder.add_boundary_face(f, patch);
        }
      }
    }
  }
  if (!l.closed_ring) {
    builder.declare_patch(l.first_side_patch);
    builder.declare_patch(l.last_side_patch);
    for (const Index k : {Index{0}, l.n_around}) {
      const std::string& patch = k == 0 ? l.first_side_patch : l.last_side_patch;
      for (Index j = 0; j < l.n_radial; ++j) {
        for (Index i = 0; i < l.n_axial; ++i) {
          const std::array<Index, 4> f = {node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                          node(i, j + 1, k)};
          builder.add_boundary_face(f, patch);
        }
      }
    }
    // The half of a fold ends on the fold's plane too.
    for (const Index i : {Index{0}, l.n_axial}) {
      const PolarEnd end = i == 0 ? l.first_end : l.last_end;
      if (end != PolarEnd::fold)
        continue;
      for (Index j = 0; j < l.n_radial; ++j) {
        for (Index k = 0; k < l.n_around; ++k) {
          const std::array<Index, 4> f = {node(i, j, k), node(i, j + 1, k), node(i, j + 1, k + 1),
                                          node(i, j, k + 1)};
          builder.add_boundary_face(f, l.first_side_patch);
        }
      }
    }
  }
  return builder.build(grid_name);
}

SurfaceMesh polar_surface(const PolarGridLayout& layout,
                          const std::function<Vec3(Index i, Index k)>& point,
                          const std::string& name) {
  check_layout(layout);
  const Numbering node(layout);
  const Index n_axial = layout.n_axial;
  SurfaceMesh body;
  body.name = name;
  body.points.reserve(static_cast<std::size_t>(node.per_layer()));
  for (Index i = 0; i <= n_axial; ++i) {
    for (Index k = 0; k < node.station_points(i); ++k)
      body.points.push_back(point(i, k));
  }
  // The quad (i, k) → (i, k+1) → (i+1, k+1) → (i+1, k) has normal e × t, out
  // of the body; at a pole it is a triangle.
  for (Index k = 0; k < layout.n_around; ++k) {
    for (Index i = 0; i < n_axial; ++i) {
      const Index a = node(i, 0, k), b = node(i, 0, k + 1), c = node(i + 1, 0, k + 1),
                  e = node(i + 1, 0, k);
      if (is_pole(layout, i)) {
        body.triangles.push_back({a, c, e});
      } else if (is_pole(layout, i + 1)) {
        body.triangles.push_back({a, b, c});
      } else {
        body.triangles.push_back({a, b, c});
        body.triangles.push_back({a, c, e});
      }
    }
  }
  return body;
}

}  // namespace oversea
