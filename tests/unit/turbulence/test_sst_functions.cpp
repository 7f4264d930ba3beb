// The SST model's pointwise functions against values worked out by hand
// from NASA TMR's SST-2003 formulas (k = 2e-3 m²/s², ω = 50 1/s,
// ν = 1e-5 m²/s unless stated), and their limits.
#include <gtest/gtest.h>

#include <cmath>

#include "turbulence/SstFunctions.hpp"

namespace oversea {
namespace {

const SstCoefficients c;

TEST(SstCoefficients, AreTheTmrSst2003Set) {
  EXPECT_EQ(c.sigma_k1, 0.85);
  EXPECT_EQ(c.sigma_omega1, 0.5);
  EXPECT_EQ(c.beta1, 0.075);
  EXPECT_EQ(c.sigma_k2, 1.0);
  EXPECT_EQ(c.sigma_omega2, 0.856);
  EXPECT_EQ(c.beta2, 0.0828);
  EXPECT_EQ(c.beta_star, 0.09);
  EXPECT_EQ(c.a1, 0.31);
  EXPECT_NEAR(c.gamma1, 0.5555555556, 1e-10);
  EXPECT_EQ(c.gamma2, 0.44);
  EXPECT_EQ(c.production_limiter, 10.0);
  EXPECT_EQ(sst_blend(0.25, 1.0, 3.0), 2.5);
}

TEST(SstFunctions, CrossDiffusionHasItsFloor) {
  // 2·0.856·20/50
  EXPECT_NEAR(sst_cross_diffusion(c, 50, 20.0), 0.6848, 1e-15);
  EXPECT_EQ(sst_cross_diffusion(c, 50, -3.0), 1e-10);
}

TEST(SstFunctions, F1IsOneAtTheWallAndFadesAway) {
  // d = 2 mm: the viscous term 500ν/(d²ω) = 25 dominates, F1 = tanh(25⁴) = 1.
  EXPECT_EQ(sst_f1(c, 2e-3, 50, 0.002, 1e-5, 1e-10), 1.0);
  // d = 20 mm: arg1 = √k/(β*ωd) = 0.496904, F1 = tanh(arg1⁴).
  EXPECT_NEAR(sst_f1(c, 2e-3, 50, 0.02, 1e-5, 1e-10), 0.0608908931791, 1e-12);
  // Strong cross diffusion CD = 68.48 bounds arg1 by 4σ_ω2 k/(CD d²) = 0.25.
  EXPECT_NEAR(sst_f1(c, 2e-3, 50, 0.02, 1e-5, sst_cross_diffusion(c, 50, 2000)),
              std::tanh(std::pow(0.25, 4)), 1e-15);
  EXPECT_LT(sst_f1(c, 2e-3, 50, 10.0, 1e-5, 1e-10), 1e-12);
}

TEST(SstFunctions, F2FollowsItsArgument) {
  // d = 20 mm: arg2 = 2√k/(β*ωd) = 0.993808.
  EXPECT_NEAR(sst_f2(c, 2e-3, 50, 0.02, 1e-5), 0.756360343057, 1e-12);
  EXPECT_NEAR(sst_f2(c, 2e-3, 50, 0.2, 1e-5), 0.00987622208296, 1e-13);
}

TEST(SstFunctions, EddyViscosityIsKOverOmegaUnlessTheStrainLimitsIt) {
  EXPECT_NEAR(sst_eddy_viscosity(c, 2e-3, 50, 1.0, 0.9), 4e-5, 1e-18);  // a1 ω > S F2
  // S F2 = 180 > a1 ω = 15.5: ν_t = a1 k / (S F2) = 3.4444e-6.
  EXPECT_NEAR(sst_eddy_viscosity(c, 2e-3, 50, 200.0, 0.9), 0.31 * 2e-3 / 180, 1e-18);
}

TEST(SstFunctions, ProductionIsLimitedToTenBetaStarKOmega) {
  EXPECT_NEAR(sst_production(c, 4e-5, 10.0, 2e-3, 50), 4e-3, 1e-17);  // ν_t S²
  EXPECT_NEAR(sst_production(c, 4e-5, 200.0, 2e-3, 50), 10 * 0.09 * 2e-3 * 50, 1e-15);
}

}  // namespace
}  // namespace oversea
