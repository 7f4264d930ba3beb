// Clearance between two body surfaces placed by rigid transforms: the gap
// between two unit spheres' triangulations, zero once they cross.
#include "assembly/BodyClearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace oversea {
namespace {

// An octahedron refined twice and pushed onto the sphere of radius r.
SurfaceMesh sphere(Real r) {
  SurfaceMesh s;
  s.name = "sphere";
  s.points = {Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),
              Vec3(0, -1, 0), Vec3(0, 0, 1),  Vec3(0, 0, -1)};
  s.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < 3; ++level) {
    std::vector<std::array<Index, 3>> finer;
    for (const auto& t : s.triangles) {
      Index m[3];
      for (int k = 0; k < 3; ++k) {
        s.points.push_back((s.points[t[k]] + s.points[t[(k + 1) % 3]]).normalized());
        m[k] = static_cast<Index>(s.points.size() - 1);
      }
      finer.push_back({t[0], m[0], m[2]});
      finer.push_back({m[0], t[1], m[1]});
      finer.push_back({m[2], m[1], t[2]});
      finer.push_back({m[0], m[1], m[2]});
    }
    s.triangles = finer;
  }
  for (Vec3& p : s.points)
    p *= r;
  return s;
}

RigidTransform at(const Vec3& x) {
  RigidTransform t;
  t.translation = x;
  return t;
}

TEST(BodyClearance, GapBetweenTwoSpheresAndZeroWhenTheyCross) {
  const SurfaceMesh a = sphere(1.0), b = sphere(0.5);
  const BodyClearance c({&a, &b});
  EXPECT_EQ(c.size(), 2);
  // Centres 3 m apart along a vertex direction: the gap is 3 − 1 − 0.5.
  EXPECT_NEAR(c.distance(0, 1, at(Vec3::Zero()), at(Vec3(3, 0, 0))), 1.5, 1e-9);
  // Along a diagonal the facets sit inside the spheres, so the gap is a
  // little wider, by less than the chord's sagitta.
  const Real diagonal = c.distance(0, 1, at(Vec3::Zero()), at(Vec3(2, 2, 1)));
  EXPECT_GT(diagonal, 1.5);
  EXPECT_LT(diagonal, 1.5 + 0.05);
  // Turning the second body about its own centre changes nothing much.
  RigidTransform turned = at(Vec3(3, 0, 0));
  turned.rotation = Eigen::AngleAxisd(0.3, Vec3::UnitZ());
  EXPECT_NEAR(c.distance(0, 1, at(Vec3::Zero()), turned), 1.5, 0.05);
  EXPECT_EQ(c.distance(0, 1, at(Vec3::Zero()), at(Vec3(1.2, 0, 0))), 0.0);
}

TEST(BodyClearance, ASurfaceWithoutTrianglesIsRefused) {
  SurfaceMesh empty;
  empty.name = "hull";
  EXPECT_THROW(BodyClearance({&empty}), InputError);
}

}  // namespace
}  // namespace oversea
