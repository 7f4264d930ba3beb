#include "turbulence/WallDistance.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "assembly/SurfaceDistance.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

// Every owned wall face of the rank as a fan of triangles about its vertex
// average (exact for the planar quads of structured grids, and a consistent
// surface otherwise): per triangle its zone, then its three corners.
std::vector<double> wall_triangles(const MeshTopology& topology, const std::vector<Vec3>& points,
                                   const std::vector<std::int32_t>& zone,
                                   const std::vector<Index>& wall_patches) {
  std::vector<double> mine;
  for (const Index p : wall_patches) {
    const Patch& patch = topology.patches[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      const Index owner = topology.owner[f];
      if (owner >= topology.n_owned_cells)
        continue;
      const Index begin = topology.face_vertex_offsets[f],
                  end = topology.face_vertex_offsets[f + 1];
      Vec3 sum = Vec3::Zero();
      for (Index k = begin; k < end; ++k)
        sum += points[topology.face_vertices[k]];
      const Vec3 centre = sum / static_cast<Real>(end - begin);
      for (Index k = begin; k < end; ++k) {
        const Vec3& a = points[topology.face_vertices[k]];
        const Vec3& b = points[topology.face_vertices[k + 1 < end ? k + 1 : begin]];
        mine.push_back(zone.empty() ? 0.0 : static_cast<double>(zone[owner]));
        for (const Vec3* v : {&centre, &a, &b})
          mine.insert(mine.end(), {v->x(), v->y(), v->z()});
      }
    }
  }
  return mine;
}

bool same(const RigidTransform& a, const RigidTransform& b) {
  return a.rotation.coeffs() == b.rotation.coeffs() && a.translation == b.translation;
}

}  // namespace

std::vector<Real> wall_distance(const MeshTopology& topology, const std::vector<Vec3>& points,
                                const FvGeometry& geometry, const std::vector<Index>& wall_patches,
                                const Communicator& comm) {
  return MovingWallDistance(topology, points, geometry.cell_centre, {}, 1, wall_patches, comm)
      .initial();
}

MovingWallDistance::MovingWallDistance(const MeshTopology& topology,
                                       const std::vector<Vec3>& points,
                                       const std::vector<Vec3>& centres,
                                       const std::vector<std::int32_t>& zone, std::int32_t n_zones,
                                       const std::vector<Index>& wall_patches,
                                       const Communicator& comm)
    : m_n_owned(topology.n_owned_cells), m_zone(zone) {
  if (m_zone.empty())
    m_zone.assign(centres.size(), 0);
  if (m_zone.size() != centres.size())
    throw std::logic_error("MovingWallDistance: zones and cell centres of different meshes");
  const std::vector<double> all =
      comm.gather_all(wall_triangles(topology, points, zone, wall_patches));
  std::vector<std::vector<Vec3>> corners(static_cast<std::size_t>(std::max(n_zones, 1)));
  for (std::size_t k = 0; k + 10 <= all.size(); k += 10) {
    const auto z = static_cast<std::size_t>(all[k]);
    if (z >= corners.size())
      throw std::logic_error("MovingWallDistance: a wall face of zone " + std::to_string(z) +
                             " of " + std::to_string(n_zones));
    for (int v = 0; v < 3; ++v)
      corners[z].emplace_back(all[k + 1 + 3 * v], all[k + 2 + 3 * v], all[k + 3 + 3 * v]);
  }
  for (std::size_t z = 0; z < corners.size(); ++z) {
    if (corners[z].empty())
      continue;
    m_wall_zones.push_back(static_cast<std::int32_t>(z));
    m_corners.push_back(std::move(corners[z]));
  }
  require_input(!m_wall_zones.empty(),
                "wall distance: no rank has a wall face (no wall patch in the case?)");
  for (std::size_t w = 0; w < m_wall_zones.size(); ++w) {
    const SurfaceDistance& walls = tree({w});
    std::vector<Real> d(centres.size());
    for (std::size_t c = 0; c < centres.size(); ++c)
      d[c] = walls.distance(centres[c]);
    m_initial.push_back(std::move(d));
  }
}

const SurfaceDistance& MovingWallDistance::tree(const std::vector<std::size_t>& wall_zones) const {
  std::unique_ptr<SurfaceDistance>& t = m_trees[wall_zones];
  if (!t) {
    std::vector<Vec3> corners;
    for (const std::size_t w : wall_zones)
      corners.insert(corners.end(), m_corners[w].begin(), m_corners[w].end());
    t = std::make_unique<SurfaceDistance>(corners);
  }
  return *t;
}

MovingWallDistance::~MovingWallDistance() = default;

std::vector<Real> MovingWallDistance::initial() const {
  std::vector<Real> d(m_zone.size(), std::numeric_limits<Real>::infinity());
  for (const std::vector<Real>& to_zone : m_initial)
    for (std::size_t c = 0; c < d.size(); ++c)
      d[c] = std::min(d[c], to_zone[c]);
  return d;
}

std::vector<Real> MovingWallDistance::distance(
    const std::vector<Vec3>& centres, const std::vector<RigidTransform>& displacement) const {
  if (centres.size() != m_zone.size() || m_n_owned > static_cast<Index>(m_zone.size()))
    throw std::logic_error("MovingWallDistance::distance: centres of another mesh");
  const std::size_t n_zones = displacement.size();
  for (const std::int32_t z : m_zone) {
    if (z < 0 || static_cast<std::size_t>(z) >= n_zones)
      throw std::logic_error("MovingWallDistance::distance: no displacement of zone " +
                             std::to_string(z));
  }
  // The wall zones in sets that move together (bitwise the same
  // displacement), in the order of their first zone.
  std::vector<std::vector<std::size_t>> bodies;
  for (std::size_t w = 0; w < m_wall_zones.size(); ++w) {
    const RigidTransform& d = displacement[static_cast<std::size_t>(m_wall_zones[w])];
    auto it = std::find_if(bodies.begin(), bodies.end(), [&](const std::vector<std::size_t>& b) {
      return same(displacement[static_cast<std::size_t>(m_wall_zones[b.front()])], d);
    });
    if (it == bodies.end())
      bodies.push_back({w});
    else
      it->push_back(w);
  }
  std::vector<Real> d(centres.size(), std::numeric_limits<Real>::infinity());
  m_last_searches = 0;
  for (const std::vector<std::size_t>& body : bodies) {
    const RigidTransform& moved =
        displacement[static_cast<std::size_t>(m_wall_zones[body.front()])];
    const RigidTransform back = moved.inverse();
    // Zones that moved exactly as these walls did.
    std::vector<char> together(n_zones);
    for (std::size_t z = 0; z < n_zones; ++z)
      together[z] = same(displacement[z], moved);
    const SurfaceDistance& walls = tree(body);
    for (std::size_t c = 0; c < static_cast<std::size_t>(m_n_owned); ++c) {
      Real to_walls = std::numeric_limits<Real>::infinity();
      if (together[static_cast<std::size_t>(m_zone[c])]) {
        for (const std::size_t w : body)
          to_walls = std::min(to_walls, m_initial[w][c]);
      } else {
        to_walls = walls.distance(back.apply_to_point(centres[c]));
        ++m_last_searches;
      }
      d[c] = std::min(d[c], to_walls);
    }
  }
  return d;
}

}  // namespace oversea
