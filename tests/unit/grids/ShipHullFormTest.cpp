// The parametric full-form hull (grids/ShipHullForm.hpp): the particulars it
// is given, the solved midbody and beam, the ends' fullness against closed
// forms, and the analytic normal against the surface's own tangents.
#include "grids/ShipHullForm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(ShipHullForm, DefaultsAreTheStudysTanker) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  // PHYSICS.md: L = 300 m, draught 17.9 m, 161 000 t; the beam is solved.
  EXPECT_EQ(hull.length(), 300.0);
  EXPECT_EQ(hull.draught(), 17.9);
  EXPECT_NEAR(hull.volume() * 1025 / 1000, 161000, 1e-6);
  EXPECT_NEAR(hull.volume(), 0.80 * 300 * hull.beam() * 17.9, 1e-6);
  EXPECT_NEAR(hull.beam(), 161000.0 * 1000 / 1025 / (0.80 * 300 * 17.9), 1e-9);
  // Full breadth and depth on the midbody, nothing at the poles.
  const Real mid = 0.5 * (hull.midbody_start() + hull.midbody_end());
  EXPECT_EQ(hull.half_breadth(mid), 0.5 * hull.beam());
  EXPECT_EQ(hull.depth(mid), 17.9);
  EXPECT_EQ(hull.section_exponent(mid), 8.0);
  EXPECT_EQ(hull.half_breadth(0.0), 0.0);
  EXPECT_EQ(hull.depth(300.0), 0.0);
  EXPECT_LT(hull.half_breadth(hull.midbody_start() - 1), 0.5 * hull.beam());
  EXPECT_LT(hull.half_breadth(hull.midbody_end() + 1), 0.5 * hull.beam());
  // Sections turn elliptic toward the poles.
  EXPECT_NEAR(hull.section_exponent(1e-6), 2.0, 1e-3);
  // The keel, the waterline and the bilge of the midship section.
  EXPECT_NEAR(hull.point(mid, 0.5 * pi).z(), 17.9, 1e-12);
  EXPECT_EQ(hull.point(mid, 0.5 * pi).y(), 0.0);
  EXPECT_EQ(hull.point(mid, 0.0).z(), 0.0);
  EXPECT_EQ(hull.point(mid, pi).z(), 0.0);
  EXPECT_NEAR(hull.point(mid, pi).y(), -0.5 * hull.beam(), 1e-12);
}

TEST(ShipHullForm, GivenBeamOverridesTheDisplacement) {
  ShipHullFormOptions o;
  o.beam = 45.0;
  o.block_coefficient = 0.82;
  const ShipHullForm hull(o);
  EXPECT_EQ(hull.beam(), 45.0);
  EXPECT_NEAR(hull.volume(), 0.82 * 300 * 45 * 17.9, 1e-6);
}

TEST(ShipHullForm, EndFullnessMatchesClosedForms) {
  // Elliptic sections everywhere (n = 2) and the depth falling over the whole
  // end: ∫(1 − u²) du = 2/3.
  EXPECT_NEAR(ship_end_fullness(2.0, 1.0, 2.0), 2.0 / 3, 1e-12);
  // Depth falling only at the very end: the waterline's quarter ellipse, π/4.
  EXPECT_NEAR(ship_end_fullness(2.0, 1e-9, 2.0), pi / 4, 1e-8);
  // p = 4, depth over the whole end: ∫(1 − u⁴)^(1/2) du = 0.874019…
  EXPECT_NEAR(ship_end_fullness(4.0, 1.0, 2.0), 0.8740191847, 1e-9);
  EXPECT_NEAR(superellipse_section_coefficient(2.0), pi / 4, 1e-15);
  EXPECT_NEAR(superellipse_section_coefficient(1e6), 1.0, 1e-5);
}

TEST(ShipHullForm, MidbodyIsSolvedFromTheBlockCoefficient) {
  // The ends' volume plus the midbody's must be C_B L B T; the volume()
  // identity would hide a wrong solve, so integrate the sections directly.
  for (Real cb : {0.7, 0.8, 0.85}) {
    ShipHullFormOptions o;
    o.block_coefficient = cb;
    if (cb < 0.75) {  // below what elliptic ends allow (0.7305)
      o.bow_exponent = 1.5;
      o.stern_exponent = 1.5;
    }
    const ShipHullForm hull(o);
    const int n = 200000;
    Real v = 0;
    for (int q = 0; q < n; ++q) {
      const Real x = (q + 0.5) * hull.length() / n;
      v += 2 * hull.half_breadth(x) * hull.depth(x) *
           superellipse_section_coefficient(hull.section_exponent(x)) * hull.length() / n;
    }
    EXPECT_NEAR(v / hull.volume(), 1.0, 2e-6) << "C_B = " << cb;
  }
}

TEST(ShipHullForm, NormalIsOrthogonalToTheSurfaceTangents) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  const Real h = 1e-6;
  for (Real x : {0.5, 5.0, 15.0, 40.0, 150.0, 200.0, 260.0, 295.0, 299.5}) {
    for (Real theta : {0.3, 1.0, 1.4, 1.7, 2.9}) {
      const Vec3 n = hull.normal(x, theta);
      const Vec3 along = (hull.point(x + h, theta) - hull.point(x - h, theta)) / (2 * h);
      const Vec3 around = (hull.point(x, theta + h) - hull.point(x, theta - h)) / (2 * h);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      EXPECT_NEAR(n.dot(along.normalized()), 0.0, 1e-6) << "x = " << x << ", theta = " << theta;
      EXPECT_NEAR(n.dot(around.normalized()), 0.0, 1e-6) << "x = " << x << ", theta = " << theta;
      // Outward: away from the section's centre on the waterline.
      EXPECT_GT(n.dot(hull.point(x, theta) - Vec3(x, 0, 0)), 0.0);
    }
  }
  // Horizontal at the waterline, so offset points stay on the sea surface.
  EXPECT_EQ(hull.normal(100.0, 0.0).z(), 0.0);
  EXPECT_EQ(hull.normal(20.0, pi).z(), 0.0);
  EXPECT_EQ(hull.normal(0.0, 1.0), Vec3(-1, 0, 0));
  EXPECT_EQ(hull.normal(300.0, 1.0), Vec3(1, 0, 0));
}

TEST(ShipHullForm, CentreOfBuoyancyLiesInTheHull) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  const Vec3 cb = hull.centre_of_buoyancy();
  // A full form: the centroid of a box-like section is just below half draught.
  EXPECT_GT(cb.z(), 0.45 * 17.9);
  EXPECT_LT(cb.z(), 0.5 * 17.9);
  // The run is longer than the entrance, so buoyancy sits forward of midlength.
  EXPECT_LT(cb.x(), 150.0);
  EXPECT_GT(cb.x(), 130.0);
}

TEST(ShipHullForm, BadParticularsAreNamed) {
  ShipHullFormOptions o;
  o.block_coefficient = 0.99;  // above C_M = 0.9785 of n = 8
  test::expect_input_error([&] { ShipHullForm{o}; }, {"block_coefficient", "section coefficient"});
  o.block_coefficient = 0.3;
  test::expect_input_error([&] { ShipHullForm{o}; }, {"block_coefficient", "smallest"});
  o = ShipHullFormOptions{};
  o.bow_exponent = 8;
  test::expect_input_error([&] { ShipHullForm{o}; }, {"bow_exponent"});
  o = ShipHullFormOptions{};
  o.forefoot_share = 0;
  test::expect_input_error([&] { ShipHullForm{o}; }, {"forefoot_share"});
  o = ShipHullFormOptions{};
  o.draught = -1;
  test::expect_input_error([&] { ShipHullForm{o}; }, {"draught"});
}

}  // namespace
}  // namespace oversea
