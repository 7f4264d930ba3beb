// Multi-block structured grids: blocks welded at shared points, periodic
// seams closed, left-handed blocks mirrored, and every structural fault an
// InputError naming the source, the block and the cell from 1.
#include "grids/MultiBlockGrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

// A block on the lattice x_i × y_j × z_k.
StructuredBlock lattice(const std::vector<Real>& x, const std::vector<Real>& y,
                        const std::vector<Real>& z) {
  StructuredBlock b;
  b.dims = {static_cast<Index>(x.size()), static_cast<Index>(y.size()),
            static_cast<Index>(z.size())};
  for (Real zk : z)
    for (Real yj : y)
      for (Real xi : x)
        b.points.emplace_back(xi, yj, zk);
  return b;
}

// An annulus 1 <= r <= 2, 0 <= z <= 0.5: i around (its last line on its
// first: a periodic seam), j outward, k along z — left-handed.
StructuredBlock annulus() {
  StructuredBlock b;
  const Index n_around = 8;
  b.dims = {n_around + 1, 3, 2};
  for (Index k = 0; k < 2; ++k)
    for (Index j = 0; j < 3; ++j)
      for (Index i = 0; i <= n_around; ++i) {
        const Real t = 2 * std::numbers::pi * i / n_around, r = 1 + 0.5 * j;
        b.points.emplace_back(r * std::cos(t), r * std::sin(t), 0.5 * k);
      }
  return b;
}

TEST(MultiBlockGrid, PeriodicSeamIsWeldedAndLeftHandedBlockMirrored) {
  MultiBlockOptions o;
  o.patches = {{0, BlockFace::jmin, "wall"}, {0, BlockFace::jmax, "outer"}};
  o.default_patch = "ends";
  const std::vector<StructuredBlock> blocks = {annulus()};
  const GeneratedGrid g = make_multi_block_grid(blocks, o, "ring");
  const MeshTopology& t = g.topology;
  EXPECT_EQ(t.n_points(), 8 * 3 * 2);
  EXPECT_EQ(t.n_cells(), 8 * 2);
  ASSERT_EQ(t.patches.size(), 3u);
  EXPECT_EQ(test::patch_size(t, "wall"), 8);
  EXPECT_EQ(test::patch_size(t, "outer"), 8);
  EXPECT_EQ(test::patch_size(t, "ends"), 2 * 8 * 2);
  const MeshGeometry geo = test::expect_valid_cells(t);
  // Octagonal prisms: (n/2) sin(2π/n) (r_o² − r_i²) h.
  EXPECT_NEAR(test::total_volume(geo), 4 * std::sin(std::numbers::pi / 4) * 3 * 0.5, 1e-12);
  EXPECT_TRUE(test::has_note(g, "left-handed, cells reordered to positive volume: block 1"));

  // The seam is interior, so naming it is a mistake.
  o.patches.push_back({0, BlockFace::imin, "seam"});
  test::expect_input_error([&] { make_multi_block_grid(blocks, o, "ring"); },
                           {"grid 'ring': block 1 imin (patch 'seam') has no boundary faces"});
}

TEST(MultiBlockGrid, StructuralFaultsNameBlockAndCell) {
  const StructuredBlock cube = lattice({0, 1}, {0, 1}, {0, 1});
  MultiBlockOptions o;
  o.source = "grid.p3d";
  auto expect_error = [&](const std::vector<StructuredBlock>& blocks, const MultiBlockOptions& opt,
                          std::initializer_list<const char*> needles) {
    test::expect_input_error([&] { make_multi_block_grid(blocks, opt, "g"); }, needles);
  };
  expect_error({lattice({0}, {0, 1}, {0, 1})}, o,
               {"grid.p3d: block 1 has 1 x 2 x 2 points; expected at least 2"});
  StructuredBlock collapsed = cube;
  collapsed.points[1] = collapsed.points[0];
  expect_error({collapsed}, o, {"grid.p3d: block 1 cell (i, j, k) = (1, 1, 1) is collapsed"});
  expect_error({lattice({0, 1, 0.5}, {0, 1}, {0, 1})}, o,
               {"grid.p3d: block 1 cell (i, j, k) = (2, 1, 1) has volume -0.5"});
  MultiBlockOptions missing = o;
  missing.patches = {{2, BlockFace::kmin, "wall"}};
  expect_error({cube}, missing, {"grid.p3d: patch 'wall' is on block 3, but the grid has 1 block"});
  MultiBlockOptions twice = o;
  twice.patches = {{0, BlockFace::kmin, "a"}, {0, BlockFace::kmin, "b"}};
  expect_error({cube}, twice, {"grid.p3d: block 1 kmin is given a patch twice"});
  MultiBlockOptions shared = o;
  shared.patches = {{0, BlockFace::imax, "wall"}};
  expect_error({cube, lattice({1, 2}, {0, 1}, {0, 1})}, shared,
               {"grid.p3d: block 1 imax (patch 'wall') has no boundary faces"});
  expect_error({cube, cube, cube}, o, {"shared by 3 block faces"});
  expect_error({}, o, {"grid.p3d: no blocks"});
}

TEST(MultiBlockGrid, FaceNamesFollowTheEnum) {
  const auto names = block_face_names();
  ASSERT_EQ(names.size(), 6u);
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(names[f], to_string(static_cast<BlockFace>(f)));
  EXPECT_EQ(names[3], "jmax");
}

}  // namespace
}  // namespace oversea
