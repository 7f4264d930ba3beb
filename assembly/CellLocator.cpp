#include "assembly/CellLocator.hpp"

#include <algorithm>

#include "assembly/PointInCell.hpp"

namespace oversea {
namespace {

constexpr Index leaf_size = 4;

}  // namespace

CellLocator::CellLocator(const MeshTopology& t, const MeshGeometry& g)
    : m_topology(&t), m_geometry(&g) {
  const Index n = t.n_cells();
  m_cell_min.assign(n, Vec3::Constant(1e300));
  m_cell_max.assign(n, Vec3::Constant(-1e300));
  for (Index c = 0; c < n; ++c) {
    for (Index i = t.cell_face_offsets[c]; i < t.cell_face_offsets[c + 1]; ++i) {
      const Index f = t.cell_faces[i];
      for (Index k = t.face_vertex_offsets[f]; k < t.face_vertex_offsets[f + 1]; ++k) {
        const Vec3& p = t.points[t.face_vertices[k]];
        m_cell_min[c] = m_cell_min[c].cwiseMin(p);
        m_cell_max[c] = m_cell_max[c].cwiseMax(p);
      }
    }
    // Inflate so points on a face (within point_in_cell's tolerance) are not
    // lost to the box test.
    const Vec3 pad = 1e-9 * (m_cell_max[c] - m_cell_min[c]) + Vec3::Constant(1e-300);
    m_cell_min[c] -= pad;
    m_cell_max[c] += pad;
    m_largest_cell = std::max(m_largest_cell, (m_cell_max[c] - m_cell_min[c]).maxCoeff());
  }

  std::vector<Index> count(n + 1, 0);
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    ++count[t.owner[f] + 1];
    ++count[t.neighbour[f] + 1];
  }
  for (Index c = 0; c < n; ++c)
    count[c + 1] += count[c];
  m_neighbour_offsets = count;
  m_neighbours.resize(count[n]);
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    m_neighbours[count[t.owner[f]]++] = t.neighbour[f];
    m_neighbours[count[t.neighbour[f]]++] = t.owner[f];
  }

  m_order.resize(n);
  for (Index c = 0; c < n; ++c)
    m_order[c] = c;
  if (n > 0) {
    m_nodes.reserve(2 * (n / leaf_size + 1));
    m_nodes.emplace_back();
    build(0, 0, n);
  }
}

// Fills node `node` with cells m_order[begin, end): median split on the longest
// axis of the cell boxes' centres. Children are stored next to each other, so
// an inner node needs one index.
void CellLocator::build(Index node, Index begin, Index end) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  Vec3 clo = lo, chi = hi;
  for (Index i = begin; i < end; ++i) {
    const Index c = m_order[i];
    lo = lo.cwiseMin(m_cell_min[c]);
    hi = hi.cwiseMax(m_cell_max[c]);
    const Vec3 mid = 0.5 * (m_cell_min[c] + m_cell_max[c]);
    clo = clo.cwiseMin(mid);
    chi = chi.cwiseMax(mid);
  }
  m_nodes[node].min = lo;
  m_nodes[node].max = hi;
  if (end - begin <= leaf_size) {
    m_nodes[node].first = begin;
    m_nodes[node].count = end - begin;
    return;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const Index middle = begin + (end - begin) / 2;
  std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end,
                   [&](Index a, Index b) {
                     return m_cell_min[a][axis] + m_cell_max[a][axis] <
                            m_cell_min[b][axis] + m_cell_max[b][axis];
                   });
  const Index first_child = static_cast<Index>(m_nodes.size());
  m_nodes[node].first = first_child;
  m_nodes[node].count = 0;
  m_nodes.emplace_back();
  m_nodes.emplace_back();
  build(first_child, begin, middle);
  build(first_child + 1, middle, end);
}

bool CellLocator::in_bounds(const Vec3& p) const {
  if (m_nodes.empty())
    return false;
  return (p.array() >= m_nodes[0].min.array()).all() && (p.array() <= m_nodes[0].max.array()).all();
}

bool CellLocator::test(Index cell, const Vec3& p) const {
  if ((p.array() < m_cell_min[cell].array()).any() || (p.array() > m_cell_max[cell].array()).any())
    return false;
  return point_in_cell(*m_topology, *m_geometry, cell, p);
}

Index CellLocator::locate(const Vec3& p, Index hint) const {
  if (!in_bounds(p))
    return -1;
  if (hint >= 0 && hint < m_topology->n_cells()) {
    if (test(hint, p))
      return hint;
    for (Index n : neighbours(hint)) {
      if (test(n, p))
        return n;
    }
  }
  // Median splits keep the depth below log2(n / leaf_size) + 2 (< 40 for any
  // Index-sized grid), and the stack never holds more than depth + 1 nodes.
  Index stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = m_nodes[stack[--top]];
    if ((p.array() < node.min.array()).any() || (p.array() > node.max.array()).any())
      continue;
    if (node.count > 0) {
      for (Index i = node.first; i < node.first + node.count; ++i) {
        if (test(m_order[i], p))
          return m_order[i];
      }
    } else {
      stack[top++] = node.first;
      stack[top++] = node.first + 1;
    }
  }
  return -1;
}

Index CellLocator::locate_near(const Vec3& p, Real slack) const {
  if (m_nodes.empty())
    return -1;
  // Boxes widened by the slack of the largest cell, then each cell's own.
  const Real margin = slack * m_largest_cell;
  auto outside = [&](const Vec3& lo, const Vec3& hi, Real pad) {
    return (p.array() < lo.array() - pad).any() || (p.array() > hi.array() + pad).any();
  };
  std::vector<Index> stack{0};
  while (!stack.empty()) {
    const Node& node = m_nodes[stack.back()];
    stack.pop_back();
    if (outside(node.min, node.max, margin))
      continue;
    if (node.count == 0) {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
      continue;
    }
    for (Index i = node.first; i < node.first + node.count; ++i) {
      const Index c = m_order[i];
      const Real pad = slack * (m_cell_max[c] - m_cell_min[c]).maxCoeff();
      if (!outside(m_cell_min[c], m_cell_max[c], pad) &&
          point_in_cell(*m_topology, *m_geometry, c, p, slack))
        return c;
    }
  }
  return -1;
}

}  // namespace oversea
