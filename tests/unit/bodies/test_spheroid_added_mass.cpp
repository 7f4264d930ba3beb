// Lamb's prolate-spheroid coefficients against reference/lamb_spheroid_added_mass.csv
// (values copied here: unit tests read no files) and the added-mass matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/SpheroidAddedMass.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(SpheroidAddedMass, MatchesLambsTableAndTheComputedColumns) {
  struct Row {
    Real l_over_d, k1_lamb, k1, k2, kprime;
  };
  const Row rows[] = {{1.5, 0.305, 0.30375, 0.62208, 0.09512},
                      {2.0, 0.209, 0.21002, 0.70421, 0.23942},
                      {4.99, 0.059, 0.05929, 0.89398, 0.6991},
                      {8.01, 0.029, 0.0292, 0.94483, 0.83968},
                      {9.97, 0.021, 0.0208, 0.96006, 0.88302}};
  for (const Row& r : rows) {
    const LambCoefficients k = lamb_spheroid_coefficients(r.l_over_d);
    EXPECT_NEAR(k.k1, r.k1, 1e-5) << r.l_over_d;
    EXPECT_NEAR(k.k1, r.k1_lamb, 2e-3) << r.l_over_d;  // Lamb's printed table
    EXPECT_NEAR(k.k2, r.k2, 1e-5) << r.l_over_d;
    EXPECT_NEAR(k.kprime, r.kprime, 1e-5) << r.l_over_d;
  }
  const LambCoefficients sphere = lamb_spheroid_coefficients(1.0);
  EXPECT_EQ(sphere.k1, 0.5);
  EXPECT_EQ(sphere.k2, 0.5);
  // Continuous onto the sphere's values.
  const LambCoefficients near = lamb_spheroid_coefficients(1.001);
  EXPECT_NEAR(near.k1, 0.5, 2e-3);
  EXPECT_NEAR(near.k2, 0.5, 2e-3);
  EXPECT_THROW(lamb_spheroid_coefficients(0.5), InputError);
}

TEST(SpheroidAddedMass, MatrixAboutAnOffsetOrigin) {
  const Real length = 70, diameter = 8, rho = 1025;
  const Real a = length / 2, b = diameter / 2;
  const Real mf = rho * 4.0 / 3.0 * std::numbers::pi * a * b * b;
  const Real i_f = mf * (a * a + b * b) / 5;
  const LambCoefficients k = lamb_spheroid_coefficients(length / diameter);
  const HydrodynamicDerivatives c = equivalent_spheroid_derivatives(length, diameter, rho);
  EXPECT_NEAR(c.added_mass(0, 0), k.k1 * mf, 1e-6 * mf);
  EXPECT_NEAR(c.added_mass(2, 2), k.k2 * mf, 1e-6 * mf);
  EXPECT_NEAR(c.added_mass(4, 4), k.kprime * i_f, 1e-6 * i_f);
  EXPECT_EQ(c.added_mass(3, 3), 0.0);
  EXPECT_EQ(c.damping, Mat6::Zero());
  // Centre 2 m forward of the origin: yaw rate at the origin sways the centre.
  const Real xc = 2;
  const HydrodynamicDerivatives o =
      equivalent_spheroid_derivatives(length, diameter, rho, Vec3(xc, 0, 0));
  EXPECT_NEAR(o.added_mass(1, 5), k.k2 * mf * xc, 1e-6 * mf);
  EXPECT_NEAR(o.added_mass(2, 4), -k.k2 * mf * xc, 1e-6 * mf);
  EXPECT_NEAR(o.added_mass(5, 5), k.kprime * i_f + k.k2 * mf * xc * xc, 1e-6 * i_f);
  EXPECT_LT((o.added_mass - o.added_mass.transpose()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_THROW(equivalent_spheroid_derivatives(-1, 1, rho), InputError);
  EXPECT_THROW(equivalent_spheroid_derivatives(1, 2, rho), InputError);
  EXPECT_THROW(equivalent_spheroid_derivatives(2, 1, 0), InputError);
  EXPECT_EQ(c.scaled(2).added_mass, 2 * c.added_mass);
}

}  // namespace
}  // namespace oversea
