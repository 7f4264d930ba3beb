#include "sim/OversetSystem.hpp"

#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/Error.hpp"
#include "mesh/MeshCombination.hpp"

namespace oversea {

CompositeGrid combine_grids(const std::vector<ComponentGrid>& grids) {
  std::vector<MeshGeometry> placed;
  std::vector<std::vector<Vec3>> points;
  placed.reserve(grids.size());
  points.reserve(grids.size());
  for (const ComponentGrid& g : grids) {
    placed.push_back(transform_geometry(g.geometry, g.transform));
    points.push_back(transform_points(g.topology.points, g.transform));
  }
  std::vector<MeshPart> parts;
  for (std::size_t k = 0; k < grids.size(); ++k)
    parts.push_back({&grids[k].topology, &placed[k], &points[k], grids[k].name});
  CombinedMesh combined = combine_meshes(parts);

  CompositeGrid out;
  out.grid.name = "overset";
  out.grid.generator = "overset";
  out.grid.topology = std::move(combined.topology);
  out.grid.geometry = std::move(combined.geometry);
  for (const ComponentGrid& g : grids)
    out.grid.patches.insert(out.grid.patches.end(), g.patches.begin(), g.patches.end());
  out.cell_offset = std::move(combined.cell_offset);
  return out;
}

std::vector<int> composite_cell_ranks(const CompositeGrid& composite, int n_ranks) {
  return partition_rcb(composite.grid.geometry.cell_centre, n_ranks);
}

LocalMesh partition_composite(const CompositeGrid& composite,
                              const OversetConnectivity& connectivity, int n_ranks, int rank,
                              const std::vector<std::vector<Index>>& more_ghosts) {
  const ComponentGrid& grid = composite.grid;  // placed: identity transform
  const std::vector<int> cell_rank = composite_cell_ranks(composite, n_ranks);
  auto global = [&](const CellRef& r) {
    return static_cast<Index>(composite.cell_offset[static_cast<std::size_t>(r.grid)] + r.cell);
  };
  std::vector<std::vector<Index>> donors_needed(static_cast<std::size_t>(n_ranks));
  for (Index i = 0; i < connectivity.n_receptors(); ++i) {
    const int r = cell_rank[static_cast<std::size_t>(global(connectivity.receptors[i]))];
    for (Index k = connectivity.donor_offsets[i]; k < connectivity.donor_offsets[i + 1]; ++k) {
      const Index d = global(connectivity.donors[k]);
      if (cell_rank[static_cast<std::size_t>(d)] != r)
        donors_needed[static_cast<std::size_t>(r)].push_back(d);
    }
  }
  for (std::size_t r = 0; r < more_ghosts.size() && r < donors_needed.size(); ++r)
    donors_needed[r].insert(donors_needed[r].end(), more_ghosts[r].begin(), more_ghosts[r].end());
  return extract_local_mesh(grid.topology, grid.geometry, cell_rank, rank, donors_needed);
}

OversetRows overset_rows(const OversetConnectivity& connectivity,
                         const std::vector<Index>& cell_offset, const LocalMesh& local) {
  const MeshTopology& t = local.topology;
  std::unordered_map<GlobalIndex, Index> local_of;
  local_of.reserve(static_cast<std::size_t>(t.n_cells()));
  for (Index c = 0; c < t.n_cells(); ++c)
    local_of.emplace(t.cell_global_ids[c], c);
  auto composite = [&](const CellRef& r) {
    return static_cast<GlobalIndex>(cell_offset[r.grid]) + r.cell;
  };

  OversetRows rows;
  rows.role.assign(static_cast<std::size_t>(t.n_cells()), OversetRole::field);
  const std::size_t n_grids = connectivity.status.size();
  rows.zone.assign(static_cast<std::size_t>(t.n_cells()), 0);
  rows.n_zones = static_cast<std::int32_t>(n_grids);
  for (Index c = 0; c < t.n_cells(); ++c) {
    const GlobalIndex id = t.cell_global_ids[c];
    std::size_t g = 0;
    while (g + 1 < n_grids && id >= cell_offset[g + 1])
      ++g;
    rows.zone[c] = static_cast<std::int32_t>(g);
    const CellStatus s = connectivity.status[g][static_cast<std::size_t>(id - cell_offset[g])];
    if (!connectivity.outranked.empty() &&
        connectivity.outranked[g][static_cast<std::size_t>(id - cell_offset[g])]) {
      if (rows.outranked.empty())
        rows.outranked.assign(static_cast<std::size_t>(t.n_cells()), 0);
      rows.outranked[c] = 1;
    }
    if (s == CellStatus::receptor)
      rows.role[c] = OversetRole::receptor;
    else if (s == CellStatus::hole || s == CellStatus::orphan)
      rows.role[c] = OversetRole::hole;
  }
  for (Index i = 0; i < connectivity.n_receptors(); ++i) {
    const auto it = local_of.find(composite(connectivity.receptors[i]));
    if (it == local_of.end() || it->second >= t.n_owned_cells)
      continue;  // another rank's receptor
    rows.receptors.push_back(it->second);
    for (Index k = connectivity.donor_offsets[i]; k < connectivity.donor_offsets[i + 1]; ++k) {
      const auto d = local_of.find(composite(connectivity.donors[k]));
      if (d == local_of.end()) {
        throw std::logic_error("overset_rows: a donor of receptor cell " +
                               std::to_string(connectivity.receptors[i].cell) + " of grid " +
                               std::to_string(connectivity.receptors[i].grid) +
                               " is not on this rank: the part was not made by "
                               "partition_composite");
      }
      rows.donors.push_back(d->second);
      rows.weights.push_back(connectivity.weights[k]);
    }
    rows.donor_offsets.push_back(static_cast<Index>(rows.donors.size()));
  }
  return rows;
}

}  // namespace oversea
