// The refined background (grids/RefinedBox.hpp): cell counts per level, the
// levels joined face to face at 2:1 and never more, closed cells filling the
// box, boxes snapped outward, and the nesting rules' errors.
#include "grids/RefinedBox.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "GridChecks.hpp"

namespace oversea {
namespace {

RefinedBoxOptions two_levels() {
  RefinedBoxOptions o;
  o.min = Vec3(0, 0, 0);
  o.max = Vec3(8, 4, 4);
  o.nx = 8, o.ny = 4, o.nz = 4;
  // Level 1 on [2, 6] x [0, 3] x [1, 3] (touching y = 0, the domain's side),
  // level 2 on [3, 5] x [0, 1.5] x [1.5, 2.5]; the second box is given off
  // the lattice and snaps outward.
  o.boxes = {{Vec3(2, 0, 1), Vec3(6, 2.5, 3)}, {Vec3(3.1, 0, 1.6), Vec3(4.9, 1.4, 2.4)}};
  return o;
}

TEST(RefinedBox, LevelsFillTheBoxFaceToFace) {
  const GeneratedGrid g = make_refined_box(two_levels(), "background");
  const MeshTopology& t = g.topology;
  // Level 0: 128 cells less the 4 x 3 x 2 = 24 under box 1; level 1: their
  // 192 children less the 4 x 3 x 2 under box 2 (snapped to [3, 5] x [0, 1.5]
  // x [1.5, 2.5]); level 2: those 24 cells' 192 children.
  const Index level2 = 8 * 6 * 4, level1 = 8 * 6 * 4 - 4 * 3 * 2, level0 = 128 - 24;
  EXPECT_EQ(t.n_cells(), level0 + level1 + level2);
  const MeshGeometry geo = test::expect_valid_cells(t);
  EXPECT_NEAR(test::total_volume(geo), 8 * 4 * 4, 1e-12);
  // Neighbours differ by 2:1 in size at most.
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    const Real ratio = geo.cell_volume[t.owner[f]] / geo.cell_volume[t.neighbour[f]];
    const bool one_to_one = std::abs(ratio - 1) < 1e-9;
    const bool two_to_one = std::abs(ratio - 8) < 1e-9 || std::abs(ratio - 0.125) < 1e-9;
    EXPECT_TRUE(one_to_one || two_to_one) << "face " << f << ": volume ratio " << ratio;
  }
  // The boundary is covered exactly: x_min has level 0's 4 x 4 faces; on y_min
  // (8 x 4 at level 0) box 1 replaces 4 x 2 faces by 8 x 4 finer ones, and
  // box 2 replaces 4 x 2 of those by 8 x 4 finer still.
  EXPECT_EQ(test::patch_size(t, "x_min"), 16);
  EXPECT_EQ(test::patch_size(t, "y_min"), (32 - 8) + (32 - 8) + 32);
  Index polyhedra = 0;
  for (CellShape s : t.cell_shapes)
    polyhedra += s == CellShape::polyhedron;
  EXPECT_GT(polyhedra, 0);
}

TEST(RefinedBox, NestingRulesNameTheBox) {
  RefinedBoxOptions o = two_levels();
  o.boxes[1].max.x() = 5.9;  // within one level-1 cell of box 1's side at 6
  test::expect_input_error([&] { make_refined_box(o, "background"); },
                           {"grid 'background'", "refinement box 2 (level 2, x 3 to 6",
                            "inside one level-1 box", "clear of its sides"});
  o = two_levels();
  o.boxes[0].max.y() = 4.5;  // outside the domain
  test::expect_input_error([&] { make_refined_box(o, "background"); }, {"refinement box 1", "y"});
  o = two_levels();
  o.boxes[1].min.y() = 0.2;  // off y = 0 now, but still fine: box 1 touches it
  EXPECT_NO_THROW(make_refined_box(o, "background"));
}

TEST(RefinedBox, SeveralBoxesOnOneLevel) {
  // Two level-2 boxes inside one level-1 box, one of them overlapping a
  // third that reaches past it: cells are made once, the levels still meet
  // at 2:1, and the box is filled.
  RefinedBoxOptions o;
  o.min = Vec3(0, 0, 0);
  o.max = Vec3(8, 4, 4);
  o.nx = 8, o.ny = 4, o.nz = 4;
  o.boxes = {{Vec3(1, 1, 1), Vec3(7, 3, 3), 1},
             {Vec3(1.5, 1.5, 1.5), Vec3(3, 2.5, 2.5), 2},
             {Vec3(5, 1.5, 1.5), Vec3(6.5, 2.5, 2.5), 2},
             {Vec3(5.5, 1.5, 1.5), Vec3(6.5, 2.0, 2.0), 2}};
  const GeneratedGrid g = make_refined_box(o, "background");
  const MeshGeometry geo = test::expect_valid_cells(g.topology);
  EXPECT_NEAR(test::total_volume(geo), 128, 1e-12);
  const MeshTopology& t = g.topology;
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    const Real ratio = geo.cell_volume[t.owner[f]] / geo.cell_volume[t.neighbour[f]];
    EXPECT_TRUE(std::abs(ratio - 1) < 1e-9 || std::abs(ratio - 8) < 1e-9 ||
                std::abs(ratio - 0.125) < 1e-9)
        << "face " << f << ": volume ratio " << ratio;
  }
  // Level 2 cells (0.25 m): 6 x 4 x 4 in each of the two disjoint boxes.
  Index finest = 0;
  for (Real v : geo.cell_volume)
    finest += std::abs(v - 0.25 * 0.25 * 0.25) < 1e-12;
  EXPECT_EQ(finest, 2 * 6 * 4 * 4);
  // A level with no box is named.
  o.boxes = {{Vec3(1, 1, 1), Vec3(7, 3, 3), 1}, {Vec3(2, 1.5, 1.5), Vec3(3, 2.5, 2.5), 3}};
  test::expect_input_error([&] { make_refined_box(o, "background"); },
                           {"no refinement box at level 2"});
}

}  // namespace
}  // namespace oversea
