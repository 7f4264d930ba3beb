#include <gtest/gtest.h>

#include <numbers>

#include "AssemblyTestGrids.hpp"
#include "assembly/BodySolid.hpp"
#include "core/Error.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {
namespace {

// Centroid and outward unit normal of triangle t.
void triangle_frame(const SurfaceMesh& s, std::size_t t, Vec3& centre, Vec3& normal) {
  const Vec3& a = s.points[s.triangles[t][0]];
  const Vec3& b = s.points[s.triangles[t][1]];
  const Vec3& c = s.points[s.triangles[t][2]];
  centre = (a + b + c) / 3.0;
  normal = (b - a).cross(c - a).normalized();
}

TEST(BodySolid, SphereInsideOutsideAndFarAway) {
  const BodySolid sphere(test::sphere_surface(1.0, 16, 32));
  EXPECT_TRUE(sphere.contains(Vec3::Zero()));
  EXPECT_TRUE(sphere.contains(Vec3(0.5, -0.3, 0.4)));
  EXPECT_TRUE(sphere.contains(Vec3(0, 0, 0.99)));
  EXPECT_FALSE(sphere.contains(Vec3(0, 0, 1.01)));
  EXPECT_FALSE(sphere.contains(Vec3(0.8, 0.8, 0.0)));
  EXPECT_FALSE(sphere.contains(Vec3(1e3, -2e3, 5e2)));
  EXPECT_FALSE(sphere.contains(Vec3(-1e-3, 0, 50)));
}

TEST(BodySolid, PointsWithinOneNanometreOfTheSurface) {
  const SurfaceMesh s = test::sphere_surface(1.0, 12, 24);
  const BodySolid sphere(s);
  for (std::size_t t = 0; t < s.triangles.size(); t += 7) {
    Vec3 centre, normal;
    triangle_frame(s, t, centre, normal);
    EXPECT_TRUE(sphere.contains(centre - 1e-9 * normal)) << "triangle " << t;
    EXPECT_FALSE(sphere.contains(centre + 1e-9 * normal)) << "triangle " << t;
    // Exactly on the surface (a vertex) counts as inside.
    EXPECT_TRUE(sphere.contains(s.points[s.triangles[t][1]])) << "triangle " << t;
  }
  // Near a vertex (the north pole), where several triangles meet.
  EXPECT_TRUE(sphere.contains(Vec3(0, 0, 1 - 1e-9)));
  EXPECT_FALSE(sphere.contains(Vec3(0, 0, 1 + 1e-9)));
}

TEST(BodySolid, CylinderAndClosestPoint) {
  const SurfaceMesh s = test::cylinder_surface(0.5, -1.0, 1.0, 64);
  const BodySolid cylinder(s);
  EXPECT_TRUE(cylinder.contains(Vec3(0.45, 0, 0.9)));
  EXPECT_TRUE(cylinder.contains(Vec3(0, 0, -1 + 1e-9)));
  EXPECT_FALSE(cylinder.contains(Vec3(0, 0, -1 - 1e-9)));
  EXPECT_FALSE(cylinder.contains(Vec3(0.51, 0, 0)));
  EXPECT_FALSE(cylinder.contains(Vec3(0.3, 0.3, 1.2)));
  // Side faces: a vertex of the polygon lies at radius 0.5 on the x axis.
  EXPECT_TRUE(cylinder.contains(Vec3(0.5 - 1e-9, 0, 0.2)));
  EXPECT_FALSE(cylinder.contains(Vec3(0.5 + 1e-9, 0, 0.2)));
  const Vec3 q = cylinder.closest_point(Vec3(2.0, 0, 0.25));
  EXPECT_NEAR(q.x(), 0.5, 1e-12);
  EXPECT_NEAR(q.y(), 0.0, 1e-12);
  EXPECT_NEAR(q.z(), 0.25, 1e-12);
  EXPECT_NEAR(cylinder.box_max().z(), 1.0, 0.0);
}

TEST(BodySolid, MovedBodyIsQueriedInItsOwnFrame) {
  const BodySolid cylinder(test::cylinder_surface(0.5, -1.0, 1.0, 64));
  // Axis turned from z onto −y (roll 90°), then moved; points are mapped back.
  const RigidTransform t =
      RigidTransform::from_euler(0.3, 0.0, std::numbers::pi / 2, Vec3(1.0, 2.0, 3.0));
  const Vec3 axis = t.apply_to_vector(Vec3::UnitZ());
  const Vec3 radial = t.apply_to_vector(Vec3::UnitX());
  const RigidTransform to_body = t.inverse();
  auto inside = [&](const Vec3& x) { return cylinder.contains(to_body.apply_to_point(x)); };
  const Vec3 centre(1.0, 2.0, 3.0);
  EXPECT_TRUE(inside(centre));
  EXPECT_TRUE(inside(centre + 0.9 * axis));
  EXPECT_FALSE(inside(centre + 1.1 * axis));
  EXPECT_TRUE(inside(centre + 0.45 * radial));
  EXPECT_FALSE(inside(centre + 0.55 * radial));
  // The untransformed position of a point inside is outside after the move.
  EXPECT_FALSE(inside(Vec3(0, 0, 0.9)));
}

TEST(BodySolid, OpenSurfaceIsAnInputError) {
  SurfaceMesh s = test::sphere_surface(1.0, 8, 8);
  s.triangles.pop_back();
  try {
    const BodySolid solid(s);
    FAIL() << "an open surface was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'sphere'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oversea
