// Receptor and hole rows: what impose_overset_rows leaves in a FaceMatrix is
// exactly the interpolation row (scaled by the replaced diagonal) or the
// hold-value row, and the pattern lists the same couplings in the same order.
#include <gtest/gtest.h>

#include "fv/OversetRows.hpp"

namespace oversea {
namespace {

// A chain of 4 cells 0-1-2-3 (faces 0:(0,1), 1:(1,2), 2:(2,3)); cell 1 is a
// receptor with donors 3 (weight 0.25) and 0 (0.75), cell 2 a hole.
struct Chain {
  std::vector<Index> owner{0, 1, 2}, neighbour{1, 2, 3};
  OversetRows rows;
  FaceMatrix m{4, 3};
  Chain() {
    rows.role = {OversetRole::field, OversetRole::receptor, OversetRole::hole, OversetRole::field};
    rows.receptors = {1};
    rows.donor_offsets = {0, 2};
    rows.donors = {3, 0};
    rows.weights = {0.25, 0.75};
    m.diagonal = {2, -4, 6, 8};
    m.upper = {-1, -1, -1};
    m.lower = {-1, -1, -1};
    m.source = {1, 2, 3, 4};
  }
};

TEST(OversetRows, ReceptorAndHoleRowsReplaceTheFlowRows) {
  Chain c;
  impose_overset_rows(c.rows, {10, 20, 30, 40}, 4, 3, c.owner, c.neighbour, c.m);
  // Receptor row 1: 4·x1 − 4·(0.25 x3 + 0.75 x0) = 0, its face couplings gone.
  EXPECT_DOUBLE_EQ(c.m.diagonal[1], 4.0);
  EXPECT_DOUBLE_EQ(c.m.source[1], 0.0);
  EXPECT_DOUBLE_EQ(c.m.lower[0], 0.0);  // row 1's coefficient of x0
  EXPECT_DOUBLE_EQ(c.m.upper[1], 0.0);  // row 1's coefficient of x2
  ASSERT_EQ(c.m.extra.size(), 2u);
  EXPECT_EQ(c.m.extra[0].row, 1);
  EXPECT_EQ(c.m.extra[0].column, 3);
  EXPECT_DOUBLE_EQ(c.m.extra[0].value, -1.0);
  EXPECT_EQ(c.m.extra[1].column, 0);
  EXPECT_DOUBLE_EQ(c.m.extra[1].value, -3.0);
  // Hole row 2: 6·x2 = 6·30.
  EXPECT_DOUBLE_EQ(c.m.diagonal[2], 6.0);
  EXPECT_DOUBLE_EQ(c.m.source[2], 180.0);
  EXPECT_DOUBLE_EQ(c.m.lower[1], 0.0);
  EXPECT_DOUBLE_EQ(c.m.upper[2], 0.0);
  // Field rows keep their couplings, also to the receptor and the hole.
  EXPECT_DOUBLE_EQ(c.m.upper[0], -1.0);
  EXPECT_DOUBLE_EQ(c.m.lower[2], -1.0);
  EXPECT_DOUBLE_EQ(c.m.source[0], 1.0);
  EXPECT_DOUBLE_EQ(c.m.diagonal[3], 8.0);
  // The pattern has the same entries in the same order.
  const auto pattern = overset_pattern(c.rows);
  ASSERT_EQ(pattern.size(), c.m.extra.size());
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    EXPECT_EQ(pattern[k].row, c.m.extra[k].row);
    EXPECT_EQ(pattern[k].column, c.m.extra[k].column);
  }
}

TEST(OversetRows, InterpolationSetsReceptorsOnly) {
  Chain c;
  std::vector<Real> x = {10, 99, 30, 40};
  interpolate_receptors(c.rows, x);
  EXPECT_DOUBLE_EQ(x[1], 0.25 * 40 + 0.75 * 10);
  EXPECT_DOUBLE_EQ(x[0], 10);
  EXPECT_DOUBLE_EQ(x[2], 30);
}

TEST(OversetRows, SelectedInterpolationSetsTheSelectedReceptorsOnly) {
  Chain c;
  c.rows.receptors = {1, 2};  // the hole as a second receptor, donors 1 and 3
  c.rows.donor_offsets = {0, 2, 4};
  c.rows.donors = {3, 0, 1, 3};
  c.rows.weights = {0.25, 0.75, 0.5, 0.5};
  std::vector<Real> x = {10, 99, 30, 40};
  interpolate_selected(c.rows, {0, 0, 1, 0}, x);
  EXPECT_DOUBLE_EQ(x[1], 99);  // not selected
  EXPECT_DOUBLE_EQ(x[2], 0.5 * 99 + 0.5 * 40);
  interpolate_selected(c.rows, {0, 1, 0, 0}, x);
  EXPECT_DOUBLE_EQ(x[1], 0.25 * 40 + 0.75 * 10);
  EXPECT_DOUBLE_EQ(x[0], 10);
}

TEST(OversetRows, VectorInterpolationSetsReceptorsOnly) {
  Chain c;
  std::vector<Vec3> x = {Vec3(1, 2, 3), Vec3(9, 9, 9), Vec3(5, 5, 5), Vec3(-3, 6, 1)};
  interpolate_receptors(c.rows, x);
  EXPECT_TRUE(x[1].isApprox(0.25 * Vec3(-3, 6, 1) + 0.75 * Vec3(1, 2, 3)));
  EXPECT_EQ(x[2], Vec3(5, 5, 5));
}

TEST(OversetRows, IblankMarksFieldReceptorAndHole) {
  Chain c;
  EXPECT_EQ(iblank_of(c.rows, 4), (std::vector<int>{1, -1, 0, 1}));
  EXPECT_EQ(iblank_of(OversetRows{}, 2), (std::vector<int>{1, 1}));
}

TEST(OversetRows, NoRowsLeaveTheMatrixAlone) {
  Chain c;
  const FaceMatrix before = c.m;
  impose_overset_rows(OversetRows{}, {1, 2, 3, 4}, 4, 3, c.owner, c.neighbour, c.m);
  EXPECT_EQ(c.m.diagonal, before.diagonal);
  EXPECT_EQ(c.m.upper, before.upper);
  EXPECT_TRUE(OversetRows{}.is_field(2));
}

}  // namespace
}  // namespace oversea
