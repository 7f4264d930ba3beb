// Spalding's law of the wall: its limits (u+ = y+ in the sublayer, the log
// law far out) and the friction velocity that inverts it.
#include <gtest/gtest.h>

#include <cmath>

#include "turbulence/WallLaw.hpp"

namespace oversea {
namespace {

TEST(WallLaw, SpaldingMeetsTheSublayerAndTheLogLaw) {
  EXPECT_NEAR(spalding_y_plus(0.5), 0.5, 1e-4);  // y+ = u+ + O(u+⁴)
  // Log law u+ = ln(y+)/κ + B at y+ = 1000 (u+ = 22.05): Spalding's y+ is
  // within a percent of 1000 there.
  const Real u_plus = std::log(1000.0) / 0.41 + 5.2;
  EXPECT_NEAR(spalding_y_plus(u_plus) / 1000.0, 1.0, 0.01);
}

TEST(WallLaw, FrictionVelocityInvertsTheLaw) {
  const Real nu = 1e-6;
  for (const Real y : {1e-6, 3e-5, 1e-3, 2e-2}) {
    const Real speed = 2.0;
    const Real u_tau = spalding_friction_velocity(speed, y, nu);
    EXPECT_NEAR(spalding_y_plus(speed / u_tau), y * u_tau / nu, 1e-9 * y * u_tau / nu)
        << "y = " << y;
  }
  // Deep in the sublayer τ_w = ν u/y.
  const Real u_tau = spalding_friction_velocity(0.01, 1e-6, nu);
  EXPECT_NEAR(u_tau * u_tau, nu * 0.01 / 1e-6, 1e-6 * nu * 0.01 / 1e-6);
  EXPECT_EQ(spalding_friction_velocity(0.0, 1e-3, nu), 0.0);
}

}  // namespace
}  // namespace oversea
