// SurfaceMesh integrals: the enclosed volume and its centroid by the
// divergence theorem, for a body far from the origin (round-off) and for a
// non-symmetric one (the centroid is not the vertex average).
#include "mesh/SurfaceMesh.hpp"

#include <gtest/gtest.h>

namespace oversea {
namespace {

// Tetrahedron with vertices a, b, c, d, outward (a, b, c, d positively oriented).
SurfaceMesh tetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  SurfaceMesh s;
  s.points = {a, b, c, d};
  s.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return s;
}

TEST(SurfaceMesh, CentroidOfATetrahedronFarFromTheOrigin) {
  const Vec3 o(1e5, -2e5, 3e4);
  const SurfaceMesh s = tetrahedron(o, o + Vec3(2, 0, 0), o + Vec3(0, 3, 0), o + Vec3(0, 0, 6));
  ASSERT_TRUE(s.is_closed_and_oriented());
  EXPECT_NEAR(s.enclosed_volume(), 6.0, 1e-4);  // 2·3·6/6, round-off of |o|³
  const Vec3 c = s.enclosed_centroid();
  EXPECT_NEAR(c.x() - o.x(), 0.5, 1e-9);
  EXPECT_NEAR(c.y() - o.y(), 0.75, 1e-9);
  EXPECT_NEAR(c.z() - o.z(), 1.5, 1e-9);
}

TEST(SurfaceMesh, CentroidOfTwoBodiesWeighsTheirVolumes) {
  // Two unit-corner tetrahedra of volumes 1/6 and 8/6: the centroid is the
  // volume-weighted mean of theirs, not the mean of the points.
  SurfaceMesh small = tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  const SurfaceMesh big = tetrahedron({10, 0, 0}, {12, 0, 0}, {10, 2, 0}, {10, 0, 2});
  const Index base = static_cast<Index>(small.points.size());
  small.points.insert(small.points.end(), big.points.begin(), big.points.end());
  for (auto t : big.triangles)
    small.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const Vec3 c = small.enclosed_centroid();
  const Vec3 expected = (1.0 * Vec3(0.25, 0.25, 0.25) + 8.0 * Vec3(10.5, 0.5, 0.5)) / 9.0;
  EXPECT_NEAR((c - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(small.enclosed_volume(), 9.0 / 6, 1e-12);
}

}  // namespace
}  // namespace oversea
