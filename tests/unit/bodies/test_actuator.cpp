// Actuator response (seed A.12–A.13): step response against the analytic
// solution and the seed's β form, the rate limit met and never exceeded, and
// a continuous hand-over when a new command arrives mid-response.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bodies/ActuatedCommand.hpp"
#include "bodies/Actuator.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;

ActuatorOptions stern_plane_actuator(Real rate_limit) {
  ActuatorOptions o;
  o.natural_frequency = 2.0;
  o.damping_ratio = 0.7;
  o.rate_limit = rate_limit;
  return o;
}

TEST(Actuator, StepResponseMatchesA13WithoutRateLimit) {
  Actuator a(stern_plane_actuator(1e3), 0);
  const Real target = -20 * deg, w = 2, z = 0.7, wd = w * std::sqrt(1 - z * z);
  a.command(1, target);
  EXPECT_EQ(a.frequency(), 2.0);
  const Real beta = std::acos(z);  // matches δ̇0 = 0
  for (Real t = 1; t < 8; t += 0.37) {
    const Real tau = t - 1;
    // Seed A.13: δ = δc − (δc − δ0)/sin β · e^{−ζωτ} sin(ωd τ + β).
    const Real seed =
        target - target / std::sin(beta) * std::exp(-z * w * tau) * std::sin(wd * tau + beta);
    EXPECT_NEAR(a.value(t), seed, 1e-15) << t;
    // And it solves A.12: δ̈ + 2ζωδ̇ + ω²δ = ω²δc (second difference of δ̇).
    const Real h = 1e-5;
    const Real accel = (a.rate(t + h) - a.rate(t - h)) / (2 * h);
    if (tau > h) {
      EXPECT_NEAR(accel + 2 * z * w * a.rate(t) + w * w * (a.value(t) - target), 0, 1e-8);
    }
  }
  EXPECT_NEAR(a.value(30), target, 1e-12);
  // Closed-form peak rate from rest: ωΔ e^{−ζ acos ζ/√(1−ζ²)}.
  EXPECT_NEAR(Actuator::peak_rate(0, 0, target, w, z),
              w * 20 * deg * std::exp(-z * std::acos(z) / std::sqrt(1 - z * z)), 1e-14);
}

TEST(Actuator, MeetsAndNeverExceedsItsRateLimit) {
  const Real limit = 4 * deg;  // 4°/s; the unlimited peak is 20.3°/s
  Actuator a(stern_plane_actuator(limit), 0);
  a.command(0, -20 * deg);
  EXPECT_LT(a.frequency(), 2.0);
  Real peak = 0;
  for (int k = 0; k <= 400000; ++k)
    peak = std::max(peak, std::abs(a.rate(1e-4 * k)));
  std::printf("rate-limited actuator: omega %.6f rad/s, sampled peak rate %.9f of limit\n",
              a.frequency(), peak / limit);
  EXPECT_LE(peak, limit * (1 + 1e-12));
  EXPECT_GE(peak, limit * (1 - 1e-6));
  EXPECT_NEAR(a.value(200), -20 * deg, 1e-9);
}

TEST(Actuator, HandOverIsContinuousInValueAndRate) {
  for (const Real limit : {1e3, 4 * deg}) {
    Actuator a(stern_plane_actuator(limit), 0);
    a.command(0, -20 * deg);
    const Actuator before = a;
    const Real t1 = 1.3;  // mid-response
    a.command(t1, 3 * deg);
    EXPECT_NEAR(a.value(t1), before.value(t1), 1e-15);
    EXPECT_NEAR(a.rate(t1), before.rate(t1), 1e-15);
    // One-sided differences across t1 agree to O(h).
    const Real h = 1e-6;
    EXPECT_NEAR((a.value(t1 + h) - a.value(t1)) / h, before.rate(t1), 1e-5);
    Real peak = 0;
    for (int k = 0; k <= 100000; ++k)
      peak = std::max(peak, std::abs(a.rate(t1 + 1e-3 * k)));
    EXPECT_LE(peak, limit * (1 + 1e-12));
    EXPECT_NEAR(a.value(400), 3 * deg, 1e-9);
    // The same command again changes nothing.
    const Real f = a.frequency();
    a.command(5, 3 * deg);
    EXPECT_EQ(a.frequency(), f);
    EXPECT_EQ(a.command_time(), t1);
  }
}

TEST(Actuator, ClipsCommandsAndHoldsOvershootAtTheStop) {
  ActuatorOptions o = stern_plane_actuator(1e3);
  o.lower_limit = -25 * deg;
  o.upper_limit = 25 * deg;
  Actuator a(o, 0);
  a.command(0, 40 * deg);
  EXPECT_NEAR(a.target(), 25 * deg, 1e-15);
  Real highest = 0;
  for (int k = 0; k < 10000; ++k)
    highest = std::max(highest, a.value(1e-3 * k));
  EXPECT_NEAR(highest, 25 * deg, 1e-15);  // ζ = 0.7 overshoots 4.6 %, held at the stop
  EXPECT_EQ(a.rate(3.0), 0.0);            // on the stop
  EXPECT_THROW(a.command(-1, 0), InputError);
  o.damping_ratio = 1;
  EXPECT_THROW(Actuator(o, 0), InputError);
}

TEST(Actuator, DrivesTheCommandedSpeed) {
  // The seed drives u_c (propeller revolutions) with the same model: 3 → 6 m/s.
  ActuatorOptions o;
  o.natural_frequency = 0.5;
  o.damping_ratio = 0.9;
  o.rate_limit = 0.2;  // m/s²
  o.lower_limit = 0;
  o.upper_limit = 8;
  Actuator speed(o, 3);
  speed.command(0, 6);
  EXPECT_EQ(speed.value(0), 3.0);
  EXPECT_NEAR(speed.value(300), 6.0, 1e-9);
  EXPECT_LE(speed.rate(5.0), 0.2 * (1 + 1e-12));
}

TEST(ActuatedCommand, FollowsTheScheduleAsAPureFunctionOfTime) {
  // S1 sternplane sequence, trim 0 before 0 s.
  const CommandSchedule s1(0, {{0, -20 * deg}, {17, -1 * deg}, {38, 3 * deg}});
  const ActuatorOptions o = stern_plane_actuator(5 * deg);
  const ActuatedCommand planes(o, s1, 0);
  Actuator by_hand(o, 0, 0);
  by_hand.command(0, -20 * deg);
  const Actuator first = by_hand;
  by_hand.command(17, -1 * deg);
  const Actuator second = by_hand;
  by_hand.command(38, 3 * deg);
  // Any evaluation order gives the actuator's value for the phase in force.
  for (const Real t : {50.0, 3.0, 16.99, 17.0, 30.0, 38.0, 0.0})
    EXPECT_EQ(planes.value(t), t < 17   ? first.value(t)
                               : t < 38 ? second.value(t)
                                        : by_hand.value(t))
        << t;
  EXPECT_EQ(planes.rate(20), second.rate(20));
  // Started mid-schedule: at rest at the value in force before the start.
  const ActuatedCommand late(o, s1, 20);
  EXPECT_EQ(late.value(20), -1 * deg);  // the 17 s tag
  EXPECT_EQ(late.value(37.5), -1 * deg);
  EXPECT_NEAR(late.value(80), 3 * deg, 1e-9);
  EXPECT_THROW(late.value(19), InputError);
}

TEST(ActuatedCommand, CommandsIssuedAsItRunsEqualAScheduleKnownBefore) {
  const ActuatorOptions o = stern_plane_actuator(5 * deg);
  const ActuatedCommand planned(o, CommandSchedule(0, {{1, -20 * deg}, {4.5, 3 * deg}}), 0);
  ActuatedCommand sampled(o, CommandSchedule(0), 0);
  // An autopilot sampling every 0.5 s, repeating its order: repeats add nothing.
  for (Real t = 0; t < 8; t += 0.5) {
    sampled.command(t, t < 1 ? 0 : t < 4.5 ? -20 * deg : 3 * deg);
    EXPECT_EQ(sampled.value(t + 0.25), planned.value(t + 0.25)) << t;
    EXPECT_EQ(sampled.rate(t + 0.25), planned.rate(t + 0.25)) << t;
  }
  EXPECT_EQ(sampled.target(), 3 * deg);
  EXPECT_THROW(sampled.command(4, 0), InputError);  // before the last command (4.5 s)
}

}  // namespace
}  // namespace oversea
