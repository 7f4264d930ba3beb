#pragma once
// Finds the cell of one grid that contains a point: a bounding-volume
// hierarchy over cell bounding boxes, then the exact point_in_cell test. Built
// once per grid in its reference frame; a moving grid is searched by mapping
// the point into that frame, so rigid motion never rebuilds it.

#include <span>
#include <vector>

#include "mesh/Mesh.hpp"
#include "mesh/MeshGeometry.hpp"

namespace oversea {

/// Point location in one grid (reference frame), with optional walk hints.
/// Keeps references to the topology and geometry, which must outlive it.
class CellLocator {
 public:
  /// Builds cell boxes, face-neighbour lists and the hierarchy.
  CellLocator(const MeshTopology& topology, const MeshGeometry& geometry);

  /// Cell containing `point` (reference frame), or −1. When `hint` is a cell,
  /// it and its face neighbours are tried first (the previous donor after a
  /// small motion, or the donor of the cell searched just before).
  Index locate(const Vec3& point, Index hint = -1) const;
  /// Cell that `point` lies in or just outside: within `slack` of the cell's
  /// size beyond its faces (barycentric, e.g. 0.05), or −1. Slower than
  /// locate(); for points that no cell contains, such as a cell centre in
  /// the sliver between a grid's warped wall faces and its body's
  /// triangulation, which is outside both.
  Index locate_near(const Vec3& point, Real slack) const;
  /// True when `point` lies in the grid's bounding box.
  bool in_bounds(const Vec3& point) const;
  /// Face neighbours of `cell` (internal faces only).
  std::span<const Index> neighbours(Index cell) const {
    return {m_neighbours.data() + m_neighbour_offsets[cell],
            m_neighbours.data() + m_neighbour_offsets[cell + 1]};
  }
  /// Lower corner of the grid's bounding box (reference frame).
  Vec3 box_min() const { return m_nodes.empty() ? Vec3::Zero() : m_nodes[0].min; }
  /// Upper corner of the grid's bounding box (reference frame).
  Vec3 box_max() const { return m_nodes.empty() ? Vec3::Zero() : m_nodes[0].max; }
  const MeshTopology& topology() const { return *m_topology; }
  const MeshGeometry& geometry() const { return *m_geometry; }

 private:
  struct Node {
    Vec3 min, max;
    Index first = 0;  ///< first child (inner node) or first entry of m_order (leaf)
    Index count = 0;  ///< cells in a leaf, 0 for an inner node (children first, first + 1)
  };
  const MeshTopology* m_topology;
  const MeshGeometry* m_geometry;
  std::vector<Vec3> m_cell_min, m_cell_max;  // per cell, slightly inflated
  Real m_largest_cell = 0;                   // largest cell box's longest side
  std::vector<Index> m_order;                // cells in leaf order
  std::vector<Node> m_nodes;
  std::vector<Index> m_neighbour_offsets, m_neighbours;

  bool test(Index cell, const Vec3& point) const;
  void build(Index node, Index begin, Index end);
};

}  // namespace oversea
