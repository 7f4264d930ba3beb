// Two-dimensional overset cases (grids one hexahedron thick in z): an annular
// O-grid about a cylinder and a rotated Cartesian patch, each over a
// Cartesian background.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "AssemblyChecks.hpp"
#include "AssemblyTestGrids.hpp"
#include "assembly/Assemble.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real z0 = -0.05, z1 = 0.05;

Real linear_2d(const Vec3& x) {
  return 1.5 + 0.7 * x.x() - 0.3 * x.y();
}

Real radius(const Vec3& x) {
  return std::hypot(x.x(), x.y());
}

/// Background [-5, 5]² (h = 0.25) and an O-grid r ∈ [0.5, 2] about a cylinder.
struct CylinderCase {
  std::unique_ptr<test::OwnedGrid> background =
      test::box_grid(Vec3(-5, -5, z0), Vec3(5, 5, z1), 40, 40, 1);
  std::unique_ptr<test::OwnedGrid> ogrid = test::annulus_grid(0.5, 2.0, 64, 24, z0, z1);
  SurfaceMesh cylinder = test::cylinder_surface(0.5, -1, 1, 128);
  static constexpr int n_around = 64, n_radial = 24;

  std::vector<OversetGrid> grids(const Vec3& offset = Vec3::Zero(), Real yaw = 0) const {
    std::vector<OversetGrid> g;
    g.push_back(make_overset_grid("background", background->topology, background->geometry));
    g.push_back(make_overset_grid("ogrid", ogrid->topology, ogrid->geometry, &cylinder));
    g[1].overset_patches = {"outer"};
    g[1].wall_patches = {"wall"};
    g[1].transform = RigidTransform::from_euler(yaw, 0, 0, offset);
    return g;
  }
};

TEST(Assemble2D, CylinderOGridOverBackground) {
  const CylinderCase c;
  const std::vector<OversetGrid> grids = c.grids();
  const OversetConnectivity conn = assemble(grids);
  const GridStatistics& bg = conn.statistics[0];
  const GridStatistics& og = conn.statistics[1];
  std::printf(
      "[cylinder] background: %d field %d receptor %d hole (%d body) %d orphan, "
      "ogrid: %d field %d receptor %d hole %d orphan, idw %d+%d, %.4f s\n",
      bg.n_field, bg.n_receptor, bg.n_hole, bg.n_body_hole, bg.n_orphan, og.n_field, og.n_receptor,
      og.n_hole, og.n_orphan, bg.n_inverse_distance, og.n_inverse_distance, conn.seconds);
  EXPECT_EQ(bg.n_orphan + og.n_orphan, 0);
  EXPECT_TRUE(conn.orphans.empty());
  EXPECT_EQ(bg.n_field + bg.n_receptor + bg.n_hole, 1600);
  EXPECT_EQ(og.n_body_hole, 0);
  // The cylinder covers centres (±0.125, ±0.125) and (±0.375, ±0.125), etc.:
  // 12 background centres lie within r < 0.5 (none near the polygon's edge).
  EXPECT_EQ(bg.n_body_hole, 12);
  const auto& bs = conn.status[0];
  for (Index cell = 0; cell < 1600; ++cell) {
    const Real r = radius(grids[0].geometry->cell_centre[cell]);
    if (r < 0.5) {
      EXPECT_EQ(bs[cell], CellStatus::hole) << "background cell " << cell << " r " << r;
    }
    // Implicit hole cutting: the O-grid is finer everywhere, so background
    // cells well inside it are holes too.
    if (r < 1.2) {
      EXPECT_EQ(bs[cell], CellStatus::hole) << "background cell " << cell << " r " << r;
    }
    if (r > 2.3) {
      EXPECT_EQ(bs[cell], CellStatus::field) << "background cell " << cell << " r " << r;
    }
  }
  // Every O-grid cell next to the outer boundary is a receptor with
  // background donors; every background receptor has O-grid donors.
  for (int i = 0; i < CylinderCase::n_around; ++i) {
    const Index cell = (CylinderCase::n_radial - 1) * CylinderCase::n_around + i;
    ASSERT_EQ(conn.status[1][cell], CellStatus::receptor) << "O-grid outer cell " << cell;
    const Index r = conn.receptor_index[1][cell];
    ASSERT_GE(r, 0);
    EXPECT_EQ(conn.donors[conn.donor_offsets[r]].grid, 0);
  }
  Index bg_receptors = 0;
  for (Index r = 0; r < conn.n_receptors(); ++r) {
    if (conn.receptors[r].grid == 0) {
      ++bg_receptors;
      EXPECT_EQ(conn.donors[conn.donor_offsets[r]].grid, 1);
    }
  }
  EXPECT_EQ(bg_receptors, bg.n_receptor);
  EXPECT_GT(bg.n_receptor, 40);  // a two-cell ring around r ≈ 1.7–2
  // The O-grid's first layers, at the wall, are field (nothing finer there).
  for (Index cell = 0; cell < 3 * CylinderCase::n_around; ++cell) {
    EXPECT_EQ(conn.status[1][cell], CellStatus::field);
  }
  EXPECT_TRUE(conn.indirect_donor_cases.empty());
  test::expect_fringe_depth(grids[0], conn.status[0], 2);
  test::expect_fringe_depth(grids[1], conn.status[1], 2);
  test::expect_valid_stencils(grids, conn, linear_2d, 1e-10);
  test::expect_valid_stencils(
      grids, conn, [](const Vec3&) { return 3.25; }, 1e-12);
  // iblank follows the statuses.
  const std::vector<int> iblank = conn.iblank_of(1);
  EXPECT_EQ(std::count(iblank.begin(), iblank.end(), -1), og.n_receptor);
  EXPECT_EQ(std::count(iblank.begin(), iblank.end(), 1), og.n_field);
}

TEST(Assemble2D, RotatedCartesianPatchOverBackground) {
  const auto background = test::box_grid(Vec3(-5, -5, z0), Vec3(5, 5, z1), 40, 40, 1);
  const auto patch = test::box_grid(Vec3(-1.5, -1.5, z0), Vec3(1.5, 1.5, z1), 30, 30, 1);
  std::vector<OversetGrid> grids;
  grids.push_back(make_overset_grid("background", background->topology, background->geometry));
  grids.push_back(make_overset_grid("patch", patch->topology, patch->geometry));
  grids[1].overset_patches = {"x_min", "x_max", "y_min", "y_max"};
  grids[1].transform = RigidTransform::from_euler(std::numbers::pi / 6, 0, 0, Vec3(0.3, -0.2, 0));
  const OversetConnectivity conn = assemble(grids);
  const GridStatistics& bg = conn.statistics[0];
  const GridStatistics& pg = conn.statistics[1];
  std::printf(
      "[patch 30deg] background: %d field %d receptor %d hole, patch: %d field %d "
      "receptor %d hole, idw %d+%d, orphans %zu\n",
      bg.n_field, bg.n_receptor, bg.n_hole, pg.n_field, pg.n_receptor, pg.n_hole,
      bg.n_inverse_distance, pg.n_inverse_distance, conn.orphans.size());
  EXPECT_TRUE(conn.orphans.empty());
  EXPECT_EQ(bg.n_body_hole + pg.n_body_hole, 0);
  EXPECT_EQ(pg.n_hole, 0);
  // The patch's boundary ring (116 cells) is all receptors, donors in the background.
  Index ring = 0;
  for (Index cell = 0; cell < 900; ++cell) {
    const int i = cell % 30, j = cell / 30;
    if (i == 0 || j == 0 || i == 29 || j == 29) {
      ++ring;
      ASSERT_EQ(conn.status[1][cell], CellStatus::receptor);
      EXPECT_EQ(conn.donors[conn.donor_offsets[conn.receptor_index[1][cell]]].grid, 0);
    }
  }
  EXPECT_EQ(ring, 116);
  // Background centres deep inside the patch (|ξ|, |η| < 0.4 in its frame,
  // beyond the fringe) are holes; those clear of it are field.
  const RigidTransform to_patch = grids[1].transform.inverse();
  for (Index cell = 0; cell < 1600; ++cell) {
    const Vec3 xi = to_patch.apply_to_point(background->geometry.cell_centre[cell]);
    const Real m = std::max(std::abs(xi.x()), std::abs(xi.y()));
    if (m < 0.4) {
      EXPECT_EQ(conn.status[0][cell], CellStatus::hole) << "background cell " << cell;
    }
    if (m > 1.8) {
      EXPECT_EQ(conn.status[0][cell], CellStatus::field) << "background cell " << cell;
    }
  }
  for (Index r = 0; r < conn.n_receptors(); ++r)
    if (conn.receptors[r].grid == 0) {
      EXPECT_EQ(conn.donors[conn.donor_offsets[r]].grid, 1);
    }
  EXPECT_GT(bg.n_receptor, 0);
  EXPECT_TRUE(conn.indirect_donor_cases.empty());
  test::expect_fringe_depth(grids[0], conn.status[0], 2);
  test::expect_fringe_depth(grids[1], conn.status[1], 2);
  test::expect_valid_stencils(grids, conn, linear_2d, 1e-10);
}

TEST(Assemble2D, ImplicitHoleCuttingShrinksTheOverlap) {
  const CylinderCase c;
  std::vector<OversetGrid> grids = c.grids();
  const OversetConnectivity implicit = assemble(grids);
  AssemblyOptions explicit_only;
  explicit_only.implicit_hole_cutting = false;
  const OversetConnectivity by_bodies = assemble(grids, explicit_only);
  grids[0].priority = 1;  // the background wins wherever it is valid
  const OversetConnectivity override = assemble(grids);

  const auto overlap = [](const OversetConnectivity& k) {
    return k.statistics[0].overlap_volume + k.statistics[1].overlap_volume;
  };
  std::printf(
      "[overlap] implicit %.4f, bodies only %.4f, background priority %.4f m^3; "
      "background holes %d / %d / %d, ogrid holes %d / %d / %d\n",
      overlap(implicit), overlap(by_bodies), overlap(override), implicit.statistics[0].n_hole,
      by_bodies.statistics[0].n_hole, override.statistics[0].n_hole, implicit.statistics[1].n_hole,
      by_bodies.statistics[1].n_hole, override.statistics[1].n_hole);
  // Cutting only by bodies keeps both grids over the whole annulus
  // (π (2² − 0.5²) · 0.1 ≈ 1.18 m³ on each grid); implicit cutting leaves a
  // ring a few cells wide.
  EXPECT_GT(overlap(by_bodies), 2.0);
  EXPECT_LT(overlap(implicit), 0.7 * overlap(by_bodies));
  EXPECT_GT(implicit.statistics[0].n_hole, 4 * implicit.statistics[0].n_body_hole);
  EXPECT_EQ(by_bodies.statistics[0].n_hole, by_bodies.statistics[0].n_body_hole);
  EXPECT_EQ(by_bodies.statistics[1].n_hole, 0);
  // With the background preferred, it keeps everything but the cylinder and
  // the O-grid shrinks to a band at the wall.
  EXPECT_EQ(override.statistics[0].n_hole, override.statistics[0].n_body_hole);
  EXPECT_GT(override.statistics[1].n_hole, CylinderCase::n_around * 10);
  for (Index cell = 0; cell < CylinderCase::n_around; ++cell) {
    EXPECT_EQ(override.status[1][cell], CellStatus::field);
  }
  for (const OversetConnectivity* k : {&implicit, &by_bodies, &override}) {
    EXPECT_TRUE(k->orphans.empty());
    test::expect_fringe_depth(grids[0], k->status[0], 2);
    test::expect_fringe_depth(grids[1], k->status[1], 2);
    test::expect_valid_stencils(grids, *k, linear_2d, 1e-10);
  }
}

TEST(Assemble2D, SmallerVolumeRatioMarginWidensTheOverlap) {
  const CylinderCase c;
  const std::vector<OversetGrid> grids = c.grids();
  const OversetConnectivity finer_wins = assemble(grids);
  AssemblyOptions wider;
  wider.volume_ratio_margin = 0.1;
  const OversetConnectivity much_finer_wins = assemble(grids, wider);
  AssemblyOptions explicit_only;
  explicit_only.implicit_hole_cutting = false;
  const OversetConnectivity by_bodies = assemble(grids, explicit_only);

  const auto overlap = [](const OversetConnectivity& k) {
    return k.statistics[0].overlap_volume + k.statistics[1].overlap_volume;
  };
  std::printf(
      "[overlap] margin 0.999 %.4f, 0.1 %.4f, bodies only %.4f m^3; "
      "background holes %d / %d\n",
      overlap(finer_wins), overlap(much_finer_wins), overlap(by_bodies),
      finer_wins.statistics[0].n_hole, much_finer_wins.statistics[0].n_hole);
  // A cell now defers only to a grid whose cell is ten times smaller, so
  // the background keeps more of the annulus: it is cut closer to the
  // cylinder (the O-grid's cells are all smaller than its own).
  EXPECT_GT(overlap(much_finer_wins), 1.3 * overlap(finer_wins));
  EXPECT_LT(overlap(much_finer_wins), overlap(by_bodies));
  EXPECT_LT(much_finer_wins.statistics[0].n_hole, finer_wins.statistics[0].n_hole);
  EXPECT_GT(much_finer_wins.statistics[0].n_hole, much_finer_wins.statistics[0].n_body_hole);
  // Where both grids now solve, the O-grid's cells (the smaller ones) stand
  // for the point: every outranked cell is a background field cell whose
  // centre lies in a smaller O-grid field cell, and the O-grid has none.
  const auto count = [](const std::vector<char>& flags) {
    return std::count(flags.begin(), flags.end(), char{1});
  };
  const std::vector<char>& outranked = much_finer_wins.outranked[0];
  std::printf("[outranked] background cells: margin 0.999 %td, 0.1 %td\n",
              count(finer_wins.outranked[0]), count(outranked));
  EXPECT_EQ(count(much_finer_wins.outranked[1]), 0);
  EXPECT_GT(count(outranked), count(finer_wins.outranked[0]) + 50);
  for (Index cell = 0; cell < c.background->topology.n_cells(); ++cell) {
    if (!outranked[cell])
      continue;
    const CellRef& d = much_finer_wins.search_hints[0][cell];
    ASSERT_EQ(much_finer_wins.status[0][cell], CellStatus::field) << "background cell " << cell;
    ASSERT_EQ(d.grid, 1);
    EXPECT_EQ(much_finer_wins.status[1][d.cell], CellStatus::field);
    EXPECT_LT(c.ogrid->geometry.cell_volume[d.cell], c.background->geometry.cell_volume[cell]);
  }
  // The fringes keep their depth and the stencils their exactness.
  EXPECT_TRUE(much_finer_wins.orphans.empty());
  test::expect_fringe_depth(grids[0], much_finer_wins.status[0], 2);
  test::expect_fringe_depth(grids[1], much_finer_wins.status[1], 2);
  test::expect_valid_stencils(grids, much_finer_wins, linear_2d, 1e-10);
}

TEST(Assemble2D, OGridStickingOutOfTheBackgroundLeavesOrphans) {
  const CylinderCase c;
  const std::vector<OversetGrid> grids = c.grids(Vec3(4.2, 0, 0));
  AssemblyOptions options;
  options.max_orphans = 1000;
  const OversetConnectivity conn = assemble(grids, options);
  // The orphans are exactly the O-grid's outer cells whose centres lie beyond x = 5.
  Index expected = 0;
  for (int i = 0; i < CylinderCase::n_around; ++i) {
    const Index cell = (CylinderCase::n_radial - 1) * CylinderCase::n_around + i;
    const bool outside = test::centre_of(grids, CellRef{1, cell}).x() > 5;
    expected += outside;
    EXPECT_EQ(conn.status[1][cell] == CellStatus::orphan, outside) << "O-grid cell " << cell;
  }
  std::printf("[orphans] %zu orphans (expected %d)\n", conn.orphans.size(), expected);
  EXPECT_GT(expected, 10);
  EXPECT_EQ(static_cast<Index>(conn.orphans.size()), expected);
  EXPECT_EQ(conn.statistics[1].n_orphan, expected);
  for (const auto& o : conn.orphans) {
    EXPECT_EQ(o.cell.grid, 1);
    EXPECT_GT(o.location.x(), 5.0);
    EXPECT_LT(std::abs(std::hypot(o.location.x() - 4.2, o.location.y()) - 1.94), 0.06);
  }
  test::expect_valid_stencils(grids, conn, linear_2d, 1e-10);

  options.max_orphans = 3;
  try {
    (void)assemble(grids, options);
    FAIL() << "orphans above max_orphans were accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("grid 'ogrid': " + std::to_string(expected) + " orphans"), std::string::npos)
        << m;
    EXPECT_NE(m.find("max_orphans (3)"), std::string::npos) << m;
  }
}

TEST(Assemble2D, ReassemblyWithHintsMatchesAFreshAssembly) {
  const CylinderCase c;
  const OversetConnectivity before = assemble(c.grids(Vec3(0.0123, -0.0071, 0), 0.004));
  const std::vector<OversetGrid> moved = c.grids(Vec3(0.0311, 0.0193, 0), 0.0213);
  const OversetConnectivity fresh = assemble(moved);
  const OversetConnectivity hinted = assemble(moved, {}, &before);
  EXPECT_NE(before.status, fresh.status);  // the motion changed something
  EXPECT_EQ(fresh.status, hinted.status);
  EXPECT_EQ(fresh.receptors, hinted.receptors);
  EXPECT_EQ(fresh.donor_offsets, hinted.donor_offsets);
  EXPECT_EQ(fresh.donors, hinted.donors);
  ASSERT_EQ(fresh.weights.size(), hinted.weights.size());
  for (std::size_t k = 0; k < fresh.weights.size(); ++k) {
    EXPECT_NEAR(fresh.weights[k], hinted.weights[k], 1e-14);
  }
  EXPECT_EQ(fresh.search_hints, hinted.search_hints);
  test::expect_valid_stencils(moved, hinted, linear_2d, 1e-10);
}

TEST(Assemble2D, UnknownOversetPatchNamesTheGrid) {
  const CylinderCase c;
  std::vector<OversetGrid> grids = c.grids();
  grids[1].overset_patches = {"outr"};
  try {
    (void)assemble(grids);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid 'ogrid': overset patch 'outr'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace oversea
