// Roll stability of a rising submarine (seed 5.2, 5.3, 5.5) by hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/RollStability.hpp"

namespace oversea {
namespace {

TEST(RollStability, IndexAndMarginMatchHandValues) {
  const Real b = 2.94e7, bg = 0.5, pitch = 20 * std::numbers::pi / 180, rho = 1025, l = 70;
  // ½ρL³ = 175 787 500; with ∂K'/∂Φ = 2e-3: U_crit = √(B BG cos θ / 351 575) = 6.2682 m/s.
  EXPECT_NEAR(roll_stability_index(b, bg, pitch, rho, l, 6, 2e-3), 0.2681962154934556, 1e-12);
  EXPECT_NEAR(roll_stability_margin(b, bg, pitch, rho, l, 6, 2e-3), 1156781.525552854, 1e-6);
  // At U = U_crit both vanish: the index is the margin's root in U.
  const Real critical = 6 + 0.2681962154934556;
  EXPECT_NEAR(roll_stability_index(b, bg, pitch, rho, l, critical, 2e-3), 0, 1e-12);
  EXPECT_NEAR(roll_stability_margin(b, bg, pitch, rho, l, critical, 2e-3) / (b * bg), 0, 1e-12);
  // Not destabilised by the flow / statically unstable.
  EXPECT_TRUE(std::isinf(roll_stability_index(b, bg, pitch, rho, l, 6, -1e-3)));
  EXPECT_EQ(roll_stability_index(b, -0.1, pitch, rho, l, 6, 2e-3), -6.0);
}

TEST(RollStability, EquilibriumRollMatchesHandValue) {
  // K_P = −150 kN m, y_G = 1 cm, W = B = 2.94e7 N, ∂K/∂Φ = 1e6 N m/rad,
  // z_B = −0.3 m: φ = −(−1.5e5 + 2.94e5) / (1e6 − 8.82e6) = 0.0184143 rad.
  EXPECT_NEAR(equilibrium_roll(-1.5e5, 0.01, 2.94e7, 1e6, -0.3, 2.94e7), 0.018414322250639385,
              1e-15);
  // Trimmed (y_G W balances K_P): no heel.
  EXPECT_NEAR(equilibrium_roll(-2.94e5, 0.01, 2.94e7, 1e6, -0.3, 2.94e7), 0, 1e-15);
  // Denominator ≥ 0: no stable equilibrium.
  EXPECT_TRUE(std::isnan(equilibrium_roll(-1.5e5, 0.01, 2.94e7, 1e7, -0.3, 2.94e7)));
}

}  // namespace
}  // namespace oversea
