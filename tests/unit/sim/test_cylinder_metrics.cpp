// Shedding statistics from force histories whose answers are known: a pure
// sinusoidal lift, a drag oscillating at twice the frequency, and a probe
// pressure difference with a known phase.
#include "sim/CylinderMetrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

struct Signals {
  std::vector<Real> t, cd, cl, dp;
};

// f Hz after a 1 s start-up of other content, to t = 5 s, sampled at 1 kHz.
Signals shedding(Real f) {
  Signals s;
  for (int k = 0; k <= 5000; ++k) {
    const Real t = 0.001 * k;
    s.t.push_back(t);
    const bool settled = t >= 1.0;
    s.cl.push_back(settled ? 1.0 * std::sin(2 * pi * f * t) : 5.0 * t);
    s.cd.push_back(settled ? 3.2 + 0.03 * std::sin(4 * pi * f * t) : 10.0);
    // In phase with the lift, so half a period after a lift maximum it is
    // at its minimum, 2.4; during the start-up it is far from that.
    s.dp.push_back(settled ? 2.5 + 0.1 * std::sin(2 * pi * f * t) : 7.0);
  }
  return s;
}

TEST(SheddingStatistics, PeriodMeansAndExtremesOfAKnownSignal) {
  const Signals s = shedding(3.0);
  CylinderReference ref;
  ref.diameter = 0.1;
  ref.speed = 1.0;
  SheddingStatistics st;
  ASSERT_TRUE(shedding_statistics(s.t, s.cd, s.cl, 1.0, ref, st, s.dp));
  EXPECT_NEAR(st.strouhal, 3.0 * 0.1 / 1.0, 1e-4);
  EXPECT_NEAR(st.cd_mean, 3.2, 1e-4);
  EXPECT_NEAR(st.cd_max, 3.23, 1e-4);
  EXPECT_NEAR(st.cl_max, 1.0, 1e-4);
  EXPECT_NEAR(st.cl_amplitude, 1.0, 1e-4);
  EXPECT_NEAR(st.cl_rms, 1.0 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(st.delta_p_half_period, 2.4, 1e-4);
  EXPECT_GE(st.periods, 10);
}

TEST(SheddingStatistics, WithoutProbesTheHalfPeriodPressureStaysUnset) {
  const Signals s = shedding(3.0);
  SheddingStatistics st;
  ASSERT_TRUE(shedding_statistics(s.t, s.cd, s.cl, 1.0, CylinderReference{}, st));
  EXPECT_EQ(st.delta_p_half_period, 0.0);
}

TEST(SheddingStatistics, FewerThanTwoPeriodsFail) {
  const Signals s = shedding(3.0);
  SheddingStatistics st;
  EXPECT_FALSE(shedding_statistics(s.t, s.cd, s.cl, 4.6, CylinderReference{}, st, s.dp));
}

}  // namespace
}  // namespace oversea
