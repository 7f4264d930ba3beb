// Partitioning a grid over ranks: balanced parts, local meshes whose owned
// cells are complete and closed, and a halo exchange that delivers the owners'
// values. Runs on any number of ranks (ctest runs it on 1 and on 2).
#include <gtest/gtest.h>

#include "core/Communicator.hpp"
#include "mesh/HaloExchange.hpp"
#include "mesh/MeshBuilder.hpp"
#include "mesh/MeshQuality.hpp"
#include "mesh/Partition.hpp"
#include "support/HexBox.hpp"

namespace oversea {
namespace {

// n×n×n hexahedra on the unit cube with one boundary patch per side.
MeshTopology cube(int n) {
  const auto x = test::linspace(0, 1, n);
  return test::hex_box(x, x, x);
}

TEST(Partition, RcbIsBalancedAndDeterministic) {
  const MeshTopology t = cube(7);
  const MeshGeometry g = compute_geometry(t);
  for (int parts : {1, 2, 3, 5}) {
    const auto a = partition_rcb(g.cell_centre, parts);
    EXPECT_EQ(a, partition_rcb(g.cell_centre, parts));
    std::vector<int> count(parts, 0);
    for (int r : a)
      ++count[r];
    const auto [lo, hi] = std::minmax_element(count.begin(), count.end());
    EXPECT_LE(*hi - *lo, 1) << parts << " parts";
  }
}

TEST(Partition, LocalMeshesCoverTheGridAndOwnedCellsAreClosed) {
  const MeshTopology t = cube(6);
  const MeshGeometry g = compute_geometry(t);
  const int parts = 3;
  const auto ranks = partition_rcb(g.cell_centre, parts);
  Index owned_total = 0, boundary_total = 0;
  Real volume = 0;
  for (int r = 0; r < parts; ++r) {
    const LocalMesh lm = extract_local_mesh(t, g, ranks, r);
    const MeshTopology& lt = lm.topology;
    owned_total += lt.n_owned_cells;
    for (const Patch& p : lt.patches)
      boundary_total += p.n_faces;
    for (Index c = 0; c < lt.n_owned_cells; ++c)
      volume += lm.geometry.cell_volume[c];
    // Every owned cell has all 6 faces locally, and they close.
    const CellQuality q = cell_quality(lt, lm.geometry);
    for (Index c = 0; c < lt.n_owned_cells; ++c) {
      EXPECT_EQ(lt.cell_face_offsets[c + 1] - lt.cell_face_offsets[c], 6);
      EXPECT_LT(q.closedness[c], 1e-14);
    }
    // Internal faces keep owner < neighbour, and ghosts come last.
    for (Index f = 0; f < lt.n_internal_faces(); ++f) {
      EXPECT_LT(lt.owner[f], lt.neighbour[f]);
      EXPECT_LT(lt.owner[f], lt.n_owned_cells);
    }
    // Face area vectors still point from owner to neighbour.
    for (Index f = 0; f < lt.n_internal_faces(); ++f) {
      const Vec3 d =
          lm.geometry.cell_centre[lt.neighbour[f]] - lm.geometry.cell_centre[lt.owner[f]];
      EXPECT_GT(d.dot(lm.geometry.face_area[f]), 0);
    }
  }
  EXPECT_EQ(owned_total, t.n_cells());
  EXPECT_EQ(boundary_total, t.n_faces() - t.n_internal_faces());
  EXPECT_NEAR(volume, 1.0, 1e-13);
}

TEST(Partition, HaloExchangeDeliversOwnerValuesOnEveryRank) {
  const Communicator comm;
  const MeshTopology t = cube(8);
  const MeshGeometry g = compute_geometry(t);
  const auto ranks = partition_rcb(g.cell_centre, comm.size());
  const LocalMesh lm = extract_local_mesh(t, g, ranks, comm.rank());
  const MeshTopology& lt = lm.topology;
  if (comm.size() > 1) {
    EXPECT_GT(lt.n_cells(), lt.n_owned_cells);
  }
  // A 3-component field known analytically from the global id; ghosts start wrong.
  std::vector<Real> field(3 * lt.n_cells(), -1.0);
  for (Index c = 0; c < lt.n_owned_cells; ++c) {
    for (int k = 0; k < 3; ++k)
      field[3 * c + k] = 10.0 * lt.cell_global_ids[c] + k;
  }
  exchange_halo(comm, lm.halo, field, 3);
  for (Index c = lt.n_owned_cells; c < lt.n_cells(); ++c) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(field[3 * c + k], 10.0 * lt.cell_global_ids[c] + k) << "ghost " << c;
    }
  }
  Real owned_volume = 0;
  for (Index c = 0; c < lt.n_owned_cells; ++c)
    owned_volume += lm.geometry.cell_volume[c];
  EXPECT_NEAR(comm.sum(owned_volume), 1.0, 1e-13);
  EXPECT_EQ(comm.sum(std::int64_t{lt.n_owned_cells}), t.n_cells());
}

// Global ids of the cells a part's halo plan receives from (or sends to) `partner`.
std::vector<GlobalIndex> listed(const LocalMesh& lm, int partner, bool sending) {
  std::vector<GlobalIndex> ids;
  for (std::size_t i = 0; i < lm.halo.ranks.size(); ++i) {
    if (lm.halo.ranks[i] != partner)
      continue;
    for (Index c : sending ? lm.halo.send_cells[i] : lm.halo.recv_cells[i])
      ids.push_back(lm.topology.cell_global_ids[c]);
  }
  return ids;
}

TEST(Partition, ExtraGhostsReachRanksThatShareNoFace) {
  // Three slabs along x: parts 0 and 2 share no face, yet part 0 needs two
  // of part 2's cells (overset donors do that) and one of its neighbour's.
  const MeshTopology t = cube(6);
  const MeshGeometry g = compute_geometry(t);
  std::vector<int> ranks(static_cast<std::size_t>(t.n_cells()));
  for (Index c = 0; c < t.n_cells(); ++c)
    ranks[c] = std::min(2, static_cast<int>(3.0 * g.cell_centre[c].x()));
  std::vector<Index> far;
  for (Index c = 0; c < t.n_cells() && far.size() < 2; ++c) {
    if (ranks[c] == 2)
      far.push_back(c);
  }
  Index near = -1, own = -1;
  for (Index c = 0; c < t.n_cells(); ++c) {
    if (ranks[c] == 1 && g.cell_centre[c].x() > 0.5)
      near = c;  // in part 1 but beyond part 0's face layer
    if (ranks[c] == 0)
      own = c;
  }
  ASSERT_GE(near, 0);
  // Duplicates and the rank's own cells are allowed in the lists.
  const std::vector<std::vector<Index>> extra{{far[1], far[0], near, far[0], own}, {}, {}};
  std::vector<LocalMesh> parts;
  for (int r = 0; r < 3; ++r)
    parts.push_back(extract_local_mesh(t, g, ranks, r, extra));
  const LocalMesh plain = extract_local_mesh(t, g, ranks, 0);
  // Part 0 has its face ghosts unchanged, then the three extra cells.
  ASSERT_EQ(parts[0].topology.n_cells(), plain.topology.n_cells() + 3);
  for (Index c = 0; c < plain.topology.n_cells(); ++c)
    EXPECT_EQ(parts[0].topology.cell_global_ids[c], plain.topology.cell_global_ids[c]);
  for (Index c = plain.topology.n_cells(); c < parts[0].topology.n_cells(); ++c) {
    const GlobalIndex id = parts[0].topology.cell_global_ids[c];
    EXPECT_TRUE(id == far[0] || id == far[1] || id == near) << id;
    EXPECT_EQ(parts[0].geometry.cell_volume[c], g.cell_volume[id]);
  }
  EXPECT_EQ(parts[0].topology.n_faces(), plain.topology.n_faces());
  // Every pair's lists agree cell for cell: what one receives, the other sends.
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (a != b) {
        EXPECT_EQ(listed(parts[a], b, false), listed(parts[b], a, true)) << a << " from " << b;
      }
    }
  }
  // Part 2 sends to part 0 although it receives nothing from it.
  EXPECT_EQ(listed(parts[2], 0, true), (std::vector<GlobalIndex>{far[0], far[1]}));
  EXPECT_TRUE(listed(parts[2], 0, false).empty());
  EXPECT_THROW(extract_local_mesh(t, g, ranks, 0, {{t.n_cells()}, {}, {}}), std::invalid_argument);
  EXPECT_THROW(extract_local_mesh(t, g, ranks, 1, {{}}), std::invalid_argument);
}

}  // namespace
}  // namespace oversea
