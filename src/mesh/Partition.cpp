#include "mesh/Partition.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

namespace oversea {
namespace {

void bisect(const std::vector<Vec3>& centres, std::vector<Index>& cells, std::size_t begin,
            std::size_t end, int first_part, int n_parts, std::vector<int>& out) {
  if (n_parts == 1) {
    for (std::size_t i = begin; i < end; ++i)
      out[cells[i]] = first_part;
    return;
  }
  Vec3 lo = Vec3::Constant(std::numeric_limits<Real>::max());
  Vec3 hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(centres[cells[i]]);
    hi = hi.cwiseMax(centres[cells[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int left_parts = n_parts / 2;
  // Sizes proportional to the part counts keep every part within one cell.
  const std::size_t n = end - begin;
  const std::size_t split =
      begin + n * static_cast<std::size_t>(left_parts) / static_cast<std::size_t>(n_parts);
  std::nth_element(cells.begin() + static_cast<std::ptrdiff_t>(begin),
                   cells.begin() + static_cast<std::ptrdiff_t>(split),
                   cells.begin() + static_cast<std::ptrdiff_t>(end), [&](Index a, Index b) {
                     const Real xa = centres[a][axis], xb = centres[b][axis];
                     return xa != xb ? xa < xb : a < b;
                   });
  bisect(centres, cells, begin, split, first_part, left_parts, out);
  bisect(centres, cells, split, end, first_part + left_parts, n_parts - left_parts, out);
}

}  // namespace

std::vector<int> partition_rcb(const std::vector<Vec3>& cell_centres, int n_parts) {
  if (n_parts < 1)
    throw std::invalid_argument("partition_rcb: n_parts must be >= 1");
  std::vector<int> out(cell_centres.size(), 0);
  std::vector<Index> cells(cell_centres.size());
  std::iota(cells.begin(), cells.end(), Index{0});
  bisect(cell_centres, cells, 0, cells.size(), 0, n_parts, out);
  return out;
}

LocalMesh extract_local_mesh(const MeshTopology& g, const MeshGeometry& gg,
                             const std::vector<int>& cell_rank, int rank,
                             const std::vector<std::vector<Index>>& extra_ghosts) {
  if (!extra_ghosts.empty() && rank >= static_cast<int>(extra_ghosts.size()))
    throw std::invalid_argument("extract_local_mesh: extra ghost lists for " +
                                std::to_string(extra_ghosts.size()) + " ranks, asked for rank " +
                                std::to_string(rank));
  const Index n_global = g.n_cells();
  std::vector<Index> local_of(n_global, -1);
  std::vector<Index> owned;
  for (Index c = 0; c < n_global; ++c) {
    if (cell_rank[c] == rank)
      owned.push_back(c);
  }
  // Ghosts: face neighbours of owned cells on other ranks, by (rank, global id).
  std::vector<std::pair<int, Index>> ghosts;
  for (Index f = 0; f < g.n_internal_faces(); ++f) {
    const Index o = g.owner[f], n = g.neighbour[f];
    if (cell_rank[o] == rank && cell_rank[n] != rank)
      ghosts.emplace_back(cell_rank[n], n);
    if (cell_rank[n] == rank && cell_rank[o] != rank)
      ghosts.emplace_back(cell_rank[o], o);
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  // Cells this rank needs beyond its face layer, after it, so that the face
  // ghosts keep the numbering they have without extras.
  if (!extra_ghosts.empty()) {
    std::vector<char> is_ghost(static_cast<std::size_t>(n_global), 0);
    for (const auto& [r, c] : ghosts)
      is_ghost[c] = 1;
    std::vector<std::pair<int, Index>> extra;
    for (const Index c : extra_ghosts[rank]) {
      if (c < 0 || c >= n_global)
        throw std::invalid_argument("extract_local_mesh: extra ghost cell " + std::to_string(c) +
                                    " outside 0.." + std::to_string(n_global - 1));
      if (cell_rank[c] != rank && !is_ghost[c])
        extra.emplace_back(cell_rank[c], c);
    }
    std::sort(extra.begin(), extra.end());
    extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
    ghosts.insert(ghosts.end(), extra.begin(), extra.end());
  }

  LocalMesh lm;
  MeshTopology& t = lm.topology;
  std::vector<Index> global_of;
  for (Index c : owned) {
    local_of[c] = static_cast<Index>(global_of.size());
    global_of.push_back(c);
  }
  for (const auto& [r, c] : ghosts) {
    local_of[c] = static_cast<Index>(global_of.size());
    global_of.push_back(c);
    lm.ghost_rank.push_back(r);
  }
  const Index n_local = static_cast<Index>(global_of.size());
  t.n_owned_cells = static_cast<Index>(owned.size());

  // Points used by local cells, renumbered in order of first use.
  std::vector<Index> point_of(g.n_points(), -1);
  auto local_point = [&](Index p) {
    if (point_of[p] < 0) {
      point_of[p] = static_cast<Index>(t.points.size());
      t.points.push_back(g.points[p]);
    }
    return point_of[p];
  };

  t.cell_vertex_offsets.push_back(0);
  for (Index lc = 0; lc < n_local; ++lc) {
    const Index c = global_of[lc];
    t.cell_shapes.push_back(g.cell_shapes[c]);
    t.cell_global_ids.push_back(g.cell_global_ids[c]);
    for (Index i = g.cell_vertex_offsets[c]; i < g.cell_vertex_offsets[c + 1]; ++i) {
      t.cell_vertices.push_back(local_point(g.cell_vertices[i]));
    }
    t.cell_vertex_offsets.push_back(static_cast<Index>(t.cell_vertices.size()));
  }

  struct LocalFace {
    Index owner, neighbour, global_face;
    bool flipped;
  };
  std::vector<LocalFace> internal;
  for (Index f = 0; f < g.n_internal_faces(); ++f) {
    const Index o = g.owner[f], n = g.neighbour[f];
    if (cell_rank[o] != rank && cell_rank[n] != rank)
      continue;
    Index lo = local_of[o], ln = local_of[n];
    const bool flipped = lo > ln;
    if (flipped)
      std::swap(lo, ln);
    internal.push_back({lo, ln, f, flipped});
  }
  std::sort(internal.begin(), internal.end(), [](const LocalFace& a, const LocalFace& b) {
    return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
  });

  t.face_vertex_offsets.push_back(0);
  auto push_face = [&](Index f, bool flipped, Index owner) {
    const Index b = g.face_vertex_offsets[f], e = g.face_vertex_offsets[f + 1];
    for (Index i = 0; i < e - b; ++i) {
      const Index v = flipped ? g.face_vertices[e - 1 - i] : g.face_vertices[b + i];
      t.face_vertices.push_back(local_point(v));
    }
    t.face_vertex_offsets.push_back(static_cast<Index>(t.face_vertices.size()));
    t.owner.push_back(owner);
    const Real sign = flipped ? -1.0 : 1.0;
    lm.geometry.face_area.push_back(sign * gg.face_area[f]);
    lm.geometry.face_centre.push_back(gg.face_centre[f]);
  };
  for (const auto& lf : internal) {
    push_face(lf.global_face, lf.flipped, lf.owner);
    t.neighbour.push_back(lf.neighbour);
  }
  for (const Patch& p : g.patches) {
    Patch lp{p.name, t.n_faces(), 0};
    for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
      if (cell_rank[g.owner[f]] != rank)
        continue;
      push_face(f, false, local_of[g.owner[f]]);
      ++lp.n_faces;
    }
    t.patches.push_back(lp);
  }
  build_cell_faces(t);

  for (Index lc = 0; lc < n_local; ++lc) {
    lm.geometry.cell_centre.push_back(gg.cell_centre[global_of[lc]]);
    lm.geometry.cell_volume.push_back(gg.cell_volume[global_of[lc]]);
  }

  // Halo plan: receive ghosts from their owners; send owned cells adjacent to
  // each other rank's cells. Both sorted by global id, so both sides agree.
  std::map<int, std::vector<Index>> send, recv;
  for (Index i = 0; i < static_cast<Index>(ghosts.size()); ++i) {
    recv[ghosts[i].first].push_back(t.n_owned_cells + i);
  }
  for (const auto& lf : internal) {
    const Index ghost = lf.neighbour >= t.n_owned_cells ? lf.neighbour : -1;
    if (ghost < 0)
      continue;
    send[lm.ghost_rank[ghost - t.n_owned_cells]].push_back(lf.owner);
  }
  // Other ranks' extra ghosts that this rank owns; a rank may need ours
  // without owning any cell next to ours.
  for (int r = 0; r < static_cast<int>(extra_ghosts.size()); ++r) {
    if (r == rank)
      continue;
    for (const Index c : extra_ghosts[r]) {
      if (c >= 0 && c < n_global && cell_rank[c] == rank)
        send[r].push_back(local_of[c]);
    }
  }
  for (auto& [r, cells] : send) {
    std::sort(cells.begin(), cells.end(),
              [&](Index a, Index b) { return t.cell_global_ids[a] < t.cell_global_ids[b]; });
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  }
  for (auto& [r, cells] : recv) {
    std::sort(cells.begin(), cells.end(),
              [&](Index a, Index b) { return t.cell_global_ids[a] < t.cell_global_ids[b]; });
  }
  std::set<int> partners;
  for (const auto& [r, cells] : recv)
    partners.insert(r);
  for (const auto& [r, cells] : send)
    partners.insert(r);
  for (const int r : partners) {
    lm.halo.ranks.push_back(r);
    lm.halo.recv_cells.push_back(recv.count(r) ? recv[r] : std::vector<Index>{});
    lm.halo.send_cells.push_back(send.count(r) ? send[r] : std::vector<Index>{});
  }
  return lm;
}

}  // namespace oversea
