// Nearest distance to open triangle sets: a unit square in the z = 0 plane.
#include <gtest/gtest.h>

#include <cmath>

#include "assembly/SurfaceDistance.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(SurfaceDistance, MeasuresToTheFaceTheEdgeAndTheCorner) {
  const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0),
                                    Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const SurfaceDistance s(square);
  EXPECT_NEAR(s.distance(Vec3(0.3, 0.6, 0.25)), 0.25, 1e-14);           // above the face
  EXPECT_NEAR(s.distance(Vec3(0.5, -2.0, 0.0)), 2.0, 1e-14);            // beside an edge
  EXPECT_NEAR(s.distance(Vec3(2.0, 2.0, 1.0)), std::sqrt(3.0), 1e-14);  // off a corner
  EXPECT_NEAR(s.distance(Vec3(0.5, 0.5, -0.1)), 0.1, 1e-14);            // open: either side
}

TEST(SurfaceDistance, NeedsWholeTriangles) {
  EXPECT_THROW(SurfaceDistance({}), InputError);
  EXPECT_THROW(SurfaceDistance({Vec3(0, 0, 0), Vec3(1, 0, 0)}), InputError);
  EXPECT_THROW(SurfaceDistance({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}), InputError);
}

}  // namespace
}  // namespace oversea
