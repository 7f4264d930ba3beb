#include "sim/MovingOverset.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "assembly/Assemble.hpp"
#include "assembly/InterpolationWeights.hpp"
#include "core/Error.hpp"
#include "flow/PimpleSolver.hpp"
#include "mesh/SweptVolume.hpp"

namespace oversea {
namespace {

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<Real>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<Real>::lowest());
  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Box& b) {
    if (!b.empty()) {
      add(b.lo);
      add(b.hi);
    }
  }
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  // The box of this box's corners mapped by t.
  Box mapped(const RigidTransform& t) const {
    Box out;
    if (empty())
      return out;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                        (k & 4) ? hi.z() : lo.z());
      out.add(t.apply_to_point(corner));
    }
    return out;
  }
};

int grid_of(const std::vector<Index>& cell_offset, GlobalIndex cell) {
  const auto it = std::upper_bound(cell_offset.begin(), cell_offset.end(), cell);
  return static_cast<int>(it - cell_offset.begin()) - 1;
}

RigidTransform displacement_of(const GridMotion* motion, Real time) {
  return motion ? motion->displacement(time) : RigidTransform{};
}

}  // namespace

std::vector<std::vector<Index>> overlap_ghosts(const CompositeGrid& composite,
                                               const std::vector<int>& cell_rank, int n_ranks,
                                               const std::vector<const GridMotion*>& motions,
                                               Real end_time, Real dt, int layers) {
  const MeshTopology& t = composite.grid.topology;
  const std::vector<Vec3>& centre = composite.grid.geometry.cell_centre;
  const Index n_cells = t.n_cells();
  const int n_grids = static_cast<int>(composite.cell_offset.size()) - 1;
  if (static_cast<int>(motions.size()) != n_grids)
    throw std::logic_error("overlap_ghosts: one motion (or null) per grid is required");
  std::vector<std::vector<Index>> out(static_cast<std::size_t>(n_ranks));
  if (std::none_of(motions.begin(), motions.end(), [](const GridMotion* m) { return m; }))
    return out;

  // Each grid's placement relative to t = 0 at every sampled time.
  std::vector<Real> times;
  const auto n_samples = static_cast<long long>(std::ceil(end_time / dt - 1e-9));
  for (long long k = 0; k <= n_samples; ++k)
    times.push_back(std::min(static_cast<Real>(k) * dt, end_time));
  // A free body's grid may go anywhere.
  std::vector<char> anywhere(static_cast<std::size_t>(n_grids), 0);
  std::vector<std::vector<RigidTransform>> placed(static_cast<std::size_t>(n_grids));
  for (int g = 0; g < n_grids; ++g) {
    anywhere[g] = motions[g] && motions[g]->type == "free";
    for (const Real time : times)
      placed[g].push_back(anywhere[g] ? RigidTransform{} : displacement_of(motions[g], time));
  }
  // The box of each rank's cell centres of each grid, at t = 0.
  std::vector<Box> own(static_cast<std::size_t>(n_ranks * n_grids));
  for (int g = 0; g < n_grids; ++g) {
    for (Index c = composite.cell_offset[g]; c < composite.cell_offset[g + 1]; ++c)
      own[static_cast<std::size_t>(cell_rank[c] * n_grids + g)].add(centre[c]);
  }
  // Face neighbours across internal faces (grids share none).
  std::vector<Index> offsets(static_cast<std::size_t>(n_cells) + 1, 0), adjacent;
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    ++offsets[t.owner[f] + 1];
    ++offsets[t.neighbour[f] + 1];
  }
  for (Index c = 0; c < n_cells; ++c)
    offsets[c + 1] += offsets[c];
  adjacent.resize(static_cast<std::size_t>(offsets.back()));
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index f = 0; f < t.n_internal_faces(); ++f) {
      adjacent[fill[t.owner[f]]++] = t.neighbour[f];
      adjacent[fill[t.neighbour[f]]++] = t.owner[f];
    }
  }

  std::vector<char> mark(static_cast<std::size_t>(n_cells));
  for (int r = 0; r < n_ranks; ++r) {
    std::fill(mark.begin(), mark.end(), 0);
    std::vector<Index> frontier;
    for (int a = 0; a < n_grids; ++a) {
      const Box& mine = own[static_cast<std::size_t>(r * n_grids + a)];
      if (mine.empty())
        continue;
      for (int b = 0; b < n_grids; ++b) {
        if (b == a || (!motions[a] && !motions[b]))
          continue;  // grids that stay put donate what the t = 0 assembly found
        // Where rank r's cells of grid a come, seen from grid b at t = 0.
        Box reach;
        if (anywhere[a] || anywhere[b]) {
          reach.add(Vec3::Constant(std::numeric_limits<Real>::lowest() / 4));
          reach.add(Vec3::Constant(std::numeric_limits<Real>::max() / 4));
        }
        for (std::size_t k = 0; k < times.size() && !(anywhere[a] || anywhere[b]); ++k) {
          reach.add(mine.mapped(placed[a][k]).mapped(placed[b][k].inverse()));
        }
        const Vec3 pad = Vec3::Constant(1e-9 * std::max(1.0, (reach.hi - reach.lo).norm()));
        reach.lo -= pad;
        reach.hi += pad;
        for (Index c = composite.cell_offset[b]; c < composite.cell_offset[b + 1]; ++c) {
          if (!mark[c] && reach.contains(centre[c])) {
            mark[c] = 1;
            frontier.push_back(c);
          }
        }
      }
    }
    // The donor cell may lie up to half a cell beyond the box, and its
    // stencil reaches `layers` face layers further.
    for (int layer = 0; layer < layers && !frontier.empty(); ++layer) {
      std::vector<Index> next;
      for (const Index c : frontier) {
        for (Index k = offsets[c]; k < offsets[c + 1]; ++k) {
          if (!mark[adjacent[k]]) {
            mark[adjacent[k]] = 1;
            next.push_back(adjacent[k]);
          }
        }
      }
      frontier = std::move(next);
    }
    for (Index c = 0; c < n_cells; ++c) {
      if (mark[c] && cell_rank[c] != r)
        out[static_cast<std::size_t>(r)].push_back(c);
    }
  }
  return out;
}

MovingOverset::MovingOverset(std::vector<OversetGrid> descriptors,
                             const OversetConnectivity& initial, std::vector<Index> cell_offset,
                             std::vector<const GridMotion*> motions, const AssemblyOptions& options,
                             const LocalMesh& local, const std::vector<std::int32_t>& zone)
    : m_descriptors(std::move(descriptors)),
      m_connectivity(initial),
      m_cell_offset(std::move(cell_offset)),
      m_motions(std::move(motions)),
      m_options(options),
      m_local(local) {
  if (m_motions.size() != m_descriptors.size() || m_cell_offset.size() != m_descriptors.size() + 1)
    throw std::logic_error("MovingOverset: one motion (or null) and offset per grid is required");
  for (const OversetGrid& d : m_descriptors)
    m_placement.push_back(d.transform);
  const MeshTopology& t = local.topology;
  m_point_zone.assign(static_cast<std::size_t>(t.n_points()), -1);
  for (Index f = 0; f < t.n_faces(); ++f) {
    for (Index k = t.face_vertex_offsets[f]; k < t.face_vertex_offsets[f + 1]; ++k)
      m_point_zone[t.face_vertices[k]] = zone[t.owner[f]];
  }
  m_local_of.reserve(static_cast<std::size_t>(t.n_cells()));
  for (Index c = 0; c < t.n_cells(); ++c)
    m_local_of.emplace(t.cell_global_ids[c], c);
}

std::vector<RigidTransform> MovingOverset::displacements(Real time) const {
  std::vector<RigidTransform> d;
  for (const GridMotion* m : m_motions)
    d.push_back(displacement_of(m, time));
  return d;
}

std::vector<Vec3> MovingOverset::points_at(Real time) const {
  return points_at(displacements(time));
}

std::vector<Vec3> MovingOverset::points_at(const std::vector<RigidTransform>& d) const {
  std::vector<Vec3> points = m_local.topology.points;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::int32_t z = m_point_zone[p];
    if (z >= 0 && m_motions[static_cast<std::size_t>(z)])
      points[p] = d[static_cast<std::size_t>(z)].apply_to_point(points[p]);
  }
  return points;
}

void MovingOverset::move(PimpleSolver& solver, Real from, Real to) const {
  move_between(solver, displacements(from), displacements(to));
}

void MovingOverset::move_between(PimpleSolver& solver, const std::vector<RigidTransform>& from,
                                 const std::vector<RigidTransform>& to) const {
  const MeshTopology& t = m_local.topology;
  const std::vector<Real> swept = swept_volumes(t, points_at(from), points_at(to));
  const std::vector<std::int32_t>& zone = solver.overset().zone;
  for (std::size_t g = 0; g < m_motions.size(); ++g) {
    if (!m_motions[g])
      continue;
    // Each grid's step with its own faces' volumes (the solver adds them up).
    std::vector<Real> mine(swept.size(), 0.0);
    for (Index f = 0; f < t.n_faces(); ++f) {
      if (zone[t.owner[f]] == static_cast<std::int32_t>(g))
        mine[f] = swept[f];
    }
    const RigidTransform step = to[g] * from[g].inverse();
    solver.move_rigidly(step, mine, static_cast<std::int32_t>(g));
  }
}

OversetUpdate MovingOverset::reassemble(Real time, const FvGeometry& geometry,
                                        const OversetRows& previous) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t g = 0; g < m_descriptors.size(); ++g) {
    if (m_motions[g])
      m_descriptors[g].transform = m_motions[g]->displacement(time) * m_placement[g];
  }
  AssemblyOptions unlimited = m_options;
  unlimited.max_orphans = std::numeric_limits<int>::max();
  OversetConnectivity next = assemble(m_descriptors, unlimited, &m_connectivity);
  check_orphan_limit(next, m_options.max_orphans);

  OversetUpdate u;
  u.rows = overset_rows(next, m_cell_offset, m_local);
  u.orphans = static_cast<Index>(next.orphans.size());
  u.receptors = next.n_receptors();
  // A hole that the body has left and that is a field cell at once (the
  // fringe is thinner than the step's motion there): its stencil is the
  // other grid's cell containing its centre and that cell's neighbours.
  const MeshTopology& t = m_local.topology;
  for (Index c = 0; c < t.n_owned_cells; ++c) {
    if (previous.role[c] != OversetRole::hole || u.rows.role[c] != OversetRole::field)
      continue;
    const GlobalIndex id = t.cell_global_ids[c];
    const int g = grid_of(m_cell_offset, id);
    const CellRef hint = next.search_hints[g][static_cast<std::size_t>(id - m_cell_offset[g])];
    if (!hint.valid())
      continue;  // nothing covers it: it keeps its value
    std::vector<Index> stencil;
    std::vector<Vec3> centres;
    auto add = [&](GlobalIndex cell) {
      const auto it = m_local_of.find(m_cell_offset[hint.grid] + cell);
      if (it != m_local_of.end() && u.rows.role[it->second] != OversetRole::hole) {
        stencil.push_back(it->second);
        centres.push_back(geometry.cell_centre[it->second]);
      }
    };
    add(hint.cell);
    for (const Index n :
         m_descriptors[hint.grid].locator->neighbours(static_cast<Index>(hint.cell)))
      add(n);
    if (stencil.empty())
      continue;
    std::vector<Real> weights(stencil.size());
    interpolation_weights(geometry.cell_centre[c], centres, m_options, weights);
    u.uncovered.receptors.push_back(c);
    u.uncovered.donors.insert(u.uncovered.donors.end(), stencil.begin(), stencil.end());
    u.uncovered.weights.insert(u.uncovered.weights.end(), weights.begin(), weights.end());
    u.uncovered.donor_offsets.push_back(static_cast<Index>(u.uncovered.donors.size()));
  }
  m_connectivity = std::move(next);
  u.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return u;
}

void MovingOverset::write_checkpoint(BinaryWriter& out) const {
  out.tag("moving-overset-v1");
  out.value(static_cast<std::uint64_t>(m_connectivity.search_hints.size()));
  for (const std::vector<CellRef>& hints : m_connectivity.search_hints)
    out.vector(hints);
}

void MovingOverset::read_checkpoint(BinaryReader& in) {
  in.expect_tag("moving-overset-v1");
  const auto n = in.value<std::uint64_t>();
  if (n != m_connectivity.search_hints.size()) {
    throw InputError("the checkpoint's donor search hints are for " + std::to_string(n) +
                     " grids; this case has " + std::to_string(m_connectivity.search_hints.size()));
  }
  for (std::size_t g = 0; g < n; ++g)
    in.vector_into(m_connectivity.search_hints[g],
                   "donor search hints of grid '" + m_descriptors[g].name + "'");
}

}  // namespace oversea
