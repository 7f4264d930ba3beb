// Force coefficients of a body in a uniform stream, checked against Stokes'
// sphere, whose drag and its split are known exactly.
#include "sim/BodyDrag.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(BodyDrag, SphereReferenceAreaIsTheFrontalDisc) {
  const BodyReference ref = sphere_reference(0.4, 2.0, 1000.0);
  EXPECT_DOUBLE_EQ(ref.area, pi * 0.04);
  EXPECT_DOUBLE_EQ(ref.speed, 2.0);
  EXPECT_DOUBLE_EQ(ref.density, 1000.0);
}

TEST(BodyDrag, StokesSphereGivesTwentyFourOverRe) {
  // Creeping flow: F = 3πμUD, one third from pressure and two thirds from
  // shear (Stokes 1851), so Cd = 24/Re, Cd_p = 8/Re, Cd_v = 16/Re. Density,
  // speed and diameter all differ from 1 so a missing factor shows.
  const Real rho = 998.0, u = 0.3, d = 0.02, nu = 1.0e-3;
  const Real mu = rho * nu, re = u * d / nu;
  const Real f = 3 * pi * mu * u * d;
  const BodyForceCoefficients c = body_force_coefficients(Vec3(f / 3, 0, 0), Vec3(2 * f / 3, 0, 0),
                                                          sphere_reference(d, u, rho));
  EXPECT_NEAR(c.cd, 24 / re, 1e-12 * c.cd);
  EXPECT_NEAR(c.cd_pressure, 8 / re, 1e-12 * c.cd);
  EXPECT_NEAR(c.cd_viscous, 16 / re, 1e-12 * c.cd);
  EXPECT_EQ(c.cy, 0.0);
  EXPECT_EQ(c.cz, 0.0);
}

TEST(BodyDrag, LateralForcesGoToTheirOwnCoefficients) {
  // q = ½·1·2²·1 = 2 N.
  const BodyReference ref{1.0, 2.0, 1.0};
  const BodyForceCoefficients c =
      body_force_coefficients(Vec3(0.0, 1.0, -0.5), Vec3(0.0, 0.2, 0.1), ref);
  EXPECT_DOUBLE_EQ(c.cd, 0.0);
  EXPECT_DOUBLE_EQ(c.cy, 0.6);
  EXPECT_DOUBLE_EQ(c.cz, -0.2);
}

TEST(BodyDrag, CliftGraceWeberCorrelation) {
  // 1.087 at Re = 100 (shared/reference/sphere_drag.json, derived value).
  ASSERT_TRUE(sphere_drag_correlation(100.0).has_value());
  EXPECT_NEAR(*sphere_drag_correlation(100.0), 1.087, 5e-4);
  // It tends to Stokes' 24/Re from above, and drag falls with Re.
  EXPECT_GT(*sphere_drag_correlation(21.0), 24.0 / 21.0);
  EXPECT_GT(*sphere_drag_correlation(50.0), *sphere_drag_correlation(200.0));
  // Only quoted for 20 < Re <= 260.
  EXPECT_FALSE(sphere_drag_correlation(20.0).has_value());
  EXPECT_TRUE(sphere_drag_correlation(260.0).has_value());
  EXPECT_FALSE(sphere_drag_correlation(300.0).has_value());
}

}  // namespace
}  // namespace oversea
