// A three-dimensional case: a fine box grid carrying a sphere, rotated and
// moved over a coarse Cartesian background. The sphere cuts holes in both
// grids (its own grid included, which extends into it).
#include <gtest/gtest.h>

#include <cmath>

#include "AssemblyChecks.hpp"
#include "AssemblyTestGrids.hpp"
#include "assembly/Assemble.hpp"

namespace oversea {
namespace {

Real linear_3d(const Vec3& x) {
  return -0.4 + 0.7 * x.x() - 0.3 * x.y() + 1.1 * x.z();
}

TEST(Assemble3D, SphereOGridOverABackground) {
  const auto background = test::box_grid(Vec3(-3, -3, -3), Vec3(3, 3, 3), 24, 24, 24);
  const auto shell = test::cubed_sphere_shell(0.5, 1.5, 8, 10);
  const SurfaceMesh sphere = test::sphere_surface(0.5, 24, 48);
  std::vector<OversetGrid> grids;
  grids.push_back(make_overset_grid("background", background->topology, background->geometry));
  grids.push_back(make_overset_grid("shell", shell->topology, shell->geometry, &sphere));
  grids[1].overset_patches = {"outer"};
  grids[1].wall_patches = {"wall"};
  const Vec3 centre(0.1, 0.05, -0.07);
  grids[1].transform = RigidTransform::from_euler(0.35, 0.2, -0.1, centre);
  const OversetConnectivity conn = assemble(grids);
  const GridStatistics& bg = conn.statistics[0];
  const GridStatistics& sh = conn.statistics[1];
  std::printf(
      "[sphere O-grid 3-D] background: %d field %d receptor %d hole (%d body), shell: %d "
      "field %d receptor %d hole (%d body), idw %d+%d, orphans %zu, %.4f s\n",
      bg.n_field, bg.n_receptor, bg.n_hole, bg.n_body_hole, sh.n_field, sh.n_receptor, sh.n_hole,
      sh.n_body_hole, bg.n_inverse_distance, sh.n_inverse_distance, conn.orphans.size(),
      conn.seconds);
  EXPECT_EQ(shell->topology.n_cells(), 6 * 8 * 8 * 10);
  EXPECT_TRUE(conn.orphans.empty());
  EXPECT_EQ(sh.n_body_hole, 0);  // its own body lies inside its wall
  // Background centres in the sphere are holes; 33 of the lattice lie within r < 0.49.
  Index inside = 0;
  for (Index c = 0; c < background->topology.n_cells(); ++c) {
    const Real r = (background->geometry.cell_centre[c] - centre).norm();
    if (r < 0.49) {
      ++inside;
      EXPECT_EQ(conn.status[0][c], CellStatus::hole) << "background cell " << c;
    }
    if (r < 0.7) {
      EXPECT_EQ(conn.status[0][c], CellStatus::hole)
          << "implicit hole, background cell " << c << " r " << r << " status "
          << to_string(conn.status[0][c]) << " hint grid " << conn.search_hints[0][c].grid;
    }
    if (r > 1.6) {
      EXPECT_EQ(conn.status[0][c], CellStatus::field) << "background cell " << c << " r " << r;
    }
  }
  EXPECT_GE(bg.n_body_hole, inside);
  EXPECT_GT(inside, 20);
  // Outer-layer shell cells are receptors fed by the background.
  for (Index c = 0; c < shell->topology.n_cells(); ++c) {
    if (c % 10 == 9) {
      ASSERT_EQ(conn.status[1][c], CellStatus::receptor) << "shell cell " << c;
      EXPECT_EQ(conn.donors[conn.donor_offsets[conn.receptor_index[1][c]]].grid, 0);
    }
  }
  for (Index r = 0; r < conn.n_receptors(); ++r) {
    if (conn.receptors[r].grid == 0) {
      EXPECT_EQ(conn.donors[conn.donor_offsets[r]].grid, 1);
    }
  }
  EXPECT_GT(bg.n_receptor, 50);
  // A few background receptors near the shell's outer edge, where field
  // donor neighbours are one-sided, fall back to inverse distance (exact for
  // constants: their weights sum to one, checked below).
  EXPECT_LE(bg.n_inverse_distance + sh.n_inverse_distance, (bg.n_receptor + sh.n_receptor) / 20);
  EXPECT_TRUE(conn.indirect_donor_cases.empty());
  test::expect_fringe_depth(grids[0], conn.status[0], 2);
  test::expect_fringe_depth(grids[1], conn.status[1], 2);
  test::expect_valid_stencils(grids, conn, linear_3d, 1e-10);
}

// A box grid that carries the sphere but does not fit it: the sphere cuts
// holes in the box grid itself too, and with no body-fitted grid the cells
// around that hole have no donor: orphans, all next to the sphere.
TEST(Assemble3D, OwnBodyCutsItsGridAndLeavesOrphansAtTheSphere) {
  const auto background = test::box_grid(Vec3(-3, -3, -3), Vec3(3, 3, 3), 24, 24, 24);
  const auto inner = test::box_grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), 20, 20, 20);
  const SurfaceMesh sphere = test::sphere_surface(0.5, 24, 48);
  std::vector<OversetGrid> grids;
  grids.push_back(make_overset_grid("background", background->topology, background->geometry));
  grids.push_back(make_overset_grid("inner", inner->topology, inner->geometry, &sphere));
  grids[1].overset_patches = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  const Vec3 centre(0.1, 0.05, -0.07);
  grids[1].transform = RigidTransform::from_euler(0.35, 0.2, -0.1, centre);
  AssemblyOptions options;
  options.max_orphans = 100000;
  const OversetConnectivity conn = assemble(grids, options);
  const GridStatistics& bg = conn.statistics[0];
  const GridStatistics& in = conn.statistics[1];
  std::printf(
      "[box carrying sphere] background: %d field %d receptor %d hole (%d body), inner: %d field "
      "%d receptor %d hole (%d body), idw %d+%d, orphans %zu, %.4f s\n",
      bg.n_field, bg.n_receptor, bg.n_hole, bg.n_body_hole, in.n_field, in.n_receptor, in.n_hole,
      in.n_body_hole, bg.n_inverse_distance, in.n_inverse_distance, conn.orphans.size(),
      conn.seconds);
  EXPECT_FALSE(conn.orphans.empty());
  for (const auto& o : conn.orphans)
    EXPECT_LT((o.location - centre).norm(), 0.5 + 2.5 * 0.25) << "orphan far from the sphere";
  // The faceted sphere's inscribed radius is ≈ 0.4947.
  for (int g = 0; g < 2; ++g) {
    Index inside = 0;
    for (Index c = 0; c < grids[g].topology->n_cells(); ++c) {
      const Real r = (test::centre_of(grids, CellRef{g, c}) - centre).norm();
      if (r < 0.49) {
        ++inside;
        EXPECT_EQ(conn.status[g][c], CellStatus::hole) << "grid " << g << " cell " << c;
      }
    }
    EXPECT_GE(conn.statistics[g].n_body_hole, inside);
  }
  // (4/3) π 0.5³ / 0.1³ ≈ 524 inner cells lie in the sphere.
  EXPECT_NEAR(in.n_body_hole, 524, 30);
  // Inner boundary cells are receptors fed by the background.
  for (Index c = 0; c < 8000; ++c) {
    const int i = c % 20, j = (c / 20) % 20, k = c / 400;
    if (i == 0 || j == 0 || k == 0 || i == 19 || j == 19 || k == 19) {
      ASSERT_EQ(conn.status[1][c], CellStatus::receptor) << "inner cell " << c;
      EXPECT_EQ(conn.donors[conn.donor_offsets[conn.receptor_index[1][c]]].grid, 0);
    }
  }
  // Some receptors there lie only in receptor or hole cells of the other
  // grid: they take the field cells around those, and are reported; every
  // donor is still a field cell, so receptor rows never chain.
  EXPECT_FALSE(conn.indirect_donor_cases.empty());
  test::expect_valid_stencils(grids, conn, linear_3d, 1e-10);
}

}  // namespace
}  // namespace oversea
