// Point welding: coincident points become the first of them, distinct ones
// stay, and points closer than the tolerance across a hash-cell border meet.
#include "grids/PointWelding.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace oversea {
namespace {

TEST(PointWelding, MergesIntoTheFirstPointWithinTolerance) {
  const std::vector<Vec3> points = {{0, 0, 0},   {1, 0, 0},    {1e-10, 0, 0}, {1, 1e-10, 0},
                                    {0.5, 0, 0}, {0.95, 0, 0}, {1.02, 0, 0}};
  const WeldedPoints w = weld_points(points, 1e-9);
  EXPECT_EQ(w.index_of, (std::vector<Index>{0, 1, 0, 1, 2, 3, 4}));
  ASSERT_EQ(w.points.size(), 5u);
  EXPECT_EQ(w.points[1], Vec3(1, 0, 0));  // the first point's coordinates are kept

  // With cells of 0.1 from x = 0, 0.95 lies in the cell next to 1's, within
  // the tolerance of it; so does 1.02.
  const WeldedPoints coarse = weld_points(points, 0.1);
  EXPECT_EQ(coarse.index_of, (std::vector<Index>{0, 1, 0, 1, 2, 1, 1}));
}

TEST(PointWelding, RejectsUnusableTolerances) {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(weld_points(points, 0.0), std::logic_error);
  EXPECT_THROW(weld_points(points, 1e-300), std::logic_error);
  EXPECT_TRUE(weld_points({}, 1.0).points.empty());
}

}  // namespace
}  // namespace oversea
