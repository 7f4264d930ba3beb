// Nearest distance to open triangle sets: a unit square in the z = 0 plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "assembly/BodySolid.hpp"
#include "assembly/SurfaceDistance.hpp"
#include "core/Error.hpp"
#include "support/TestSolids.hpp"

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

TEST(SurfaceDistance, FindsEveryRegionOfATriangle) {
  // Corners a = 0, b = (2, 0, 0), c = (0, 1, 0), each query 0.5 above z = 0.
  const SurfaceDistance s({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)});
  auto above = [&](Real x, Real y) { return s.distance(Vec3(x, y, 0.5)); };
  auto with_height = [](Real in_plane) { return std::hypot(in_plane, 0.5); };
  EXPECT_NEAR(above(0.5, 0.25), 0.5, 1e-14);                            // face
  EXPECT_NEAR(above(-1, -1), with_height(std::sqrt(2.0)), 1e-14);       // corner a
  EXPECT_NEAR(above(3, -1), with_height(std::sqrt(2.0)), 1e-14);        // corner b
  EXPECT_NEAR(above(-0.5, 2), with_height(std::hypot(0.5, 1)), 1e-14);  // corner c
  EXPECT_NEAR(above(1, -0.75), with_height(0.75), 1e-14);               // edge ab
  EXPECT_NEAR(above(-0.25, 0.5), with_height(0.25), 1e-14);             // edge ca
  // Edge bc: the line x + 2y = 2, its normal (1, 2)/sqrt(5).
  EXPECT_NEAR(above(1.5, 1), with_height(1.5 / std::sqrt(5.0)), 1e-14);
}

TEST(SurfaceDistance, IsTheNearestOfManyTriangles) {
  // A few thousand scattered triangles against every one of them in turn:
  // the tree must not skip the nearest.
  std::vector<Vec3> corners;
  std::uint64_t state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<Real>(state >> 11) / static_cast<Real>(1ULL << 53);
  };
  for (int k = 0; k < 3000; ++k) {
    const Vec3 centre(10 * uniform(), 3 * uniform(), uniform());
    for (int v = 0; v < 3; ++v)
      corners.push_back(centre + 0.2 * Vec3(uniform(), uniform(), uniform()));
  }
  const SurfaceDistance s(corners);
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(14 * uniform() - 2, 7 * uniform() - 2, 5 * uniform() - 2);
    Real nearest = std::numeric_limits<Real>::infinity();
    for (std::size_t k = 0; k < corners.size(); k += 3)
      nearest = std::min(nearest,
                         SurfaceDistance({corners[k], corners[k + 1], corners[k + 2]}).distance(p));
    EXPECT_EQ(s.distance(p), nearest) << "query " << q;
  }
}

TEST(SurfaceDistance, AgreesWithCgalsClosestPointOnAHull) {
  // The wall distance's own tree against CGAL's AABB tree (BodySolid) on a
  // slender spheroid's 3 000 triangles, at points inside and outside it,
  // near and far.
  const SurfaceMesh hull = test::ellipsoid_surface(Vec3(0.5, 0.5, 4.0), 40, 36, Vec3(1, -2, 0.5));
  std::vector<Vec3> corners;
  for (const auto& t : hull.triangles)
    for (Index v : t)
      corners.push_back(hull.points[v]);
  const SurfaceDistance ours(corners);
  const BodySolid cgal(hull);
  std::uint64_t state = 2024;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<Real>(state >> 11) / static_cast<Real>(1ULL << 53);
  };
  int inside = 0;
  for (int q = 0; q < 2000; ++q) {
    const Vec3 p =
        Vec3(1, -2, 0.5) + Vec3(3 * uniform() - 1.5, 3 * uniform() - 1.5, 10 * uniform() - 5);
    inside += cgal.contains(p) ? 1 : 0;
    EXPECT_NEAR(ours.distance(p), (cgal.closest_point(p) - p).norm(), 1e-12) << "query " << q;
  }
  EXPECT_GT(inside, 50);  // both sides of the wall were asked
}

TEST(SurfaceDistance, NeedsWholeTriangles) {
  EXPECT_THROW(SurfaceDistance({}), InputError);
  EXPECT_THROW(SurfaceDistance({Vec3(0, 0, 0), Vec3(1, 0, 0)}), InputError);
  EXPECT_THROW(SurfaceDistance({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}), InputError);
}

}  // namespace
}  // namespace oversea
