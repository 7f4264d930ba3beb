// Autopilot: pitch and depth keeping on simple linear plants reach the
// set-point with no steady error (integral action against a constant
// disturbance), the reaction delay shifts the response by the delay, heading
// errors wrap, and outputs respect the plane limits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "bodies/Autopilot.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;

// First-order pitch plant τ θ̇ = −θ + b δs + d: a positive plane angle pitches
// the bow down (b < 0, SUBOFF sign), d a constant trim disturbance.
struct PitchPlant {
  Real tau = 2, b = -1.5, d = 0.05;
  Real theta = 0, depth = 100, speed = 3;
  Real rate(Real plane) const { return (-theta + b * plane + d) / tau; }
  AutopilotMeasurement measured(Real plane) const {
    AutopilotMeasurement m;
    m.pitch = theta;
    m.pitch_rate = rate(plane);
    m.depth = depth;
    m.depth_rate = -speed * std::sin(theta);
    return m;
  }
};

AutopilotOptions gains() {
  AutopilotOptions o;
  o.pitch = {2.0, 1.0, 0.5};
  o.depth = {0.05, 0.002, 0.3};
  o.heading = {1.0, 0.1, 0.5};
  return o;
}

// Pitch history of the plant under the autopilot, one entry per step of
// 1/64 s (exact in binary, so shifted runs sample the same instants), with the
// disturbance switched on at `disturbance_time`.
std::vector<Real> run_pitch(AutopilotOptions o, Real order_time, Real disturbance_time, Real t_end,
                            bool integral = true) {
  if (!integral)
    o.pitch.integral = 0;
  Autopilot pilot(o);
  pilot.order_pitch(order_time, 10 * deg);
  PitchPlant plant;
  plant.d = 0;  // at rest at θ = 0 before the order
  Real plane = 0;
  std::vector<Real> history;
  const Real dt = 1.0 / 64;
  for (int k = 0; k * dt < t_end; ++k) {
    const Real t = k * dt;
    if (t >= disturbance_time)
      plant.d = 0.05;  // so the integral has work to do
    plane = pilot.update(t, plant.measured(plane)).stern_planes;
    plant.theta += dt * plant.rate(plane);
    history.push_back(plant.theta);
  }
  return history;
}

TEST(Autopilot, PitchKeepingHasNoSteadyError) {
  const std::vector<Real> with = run_pitch(gains(), 0, 0, 60);
  const std::vector<Real> without = run_pitch(gains(), 0, 0, 60, false);
  std::printf("pitch keeping: final error %.3e rad with integral, %.3e without\n",
              with.back() - 10 * deg, without.back() - 10 * deg);
  EXPECT_NEAR(with.back(), 10 * deg, 1e-6);
  EXPECT_GT(std::abs(without.back() - 10 * deg), 1e-3);  // P-D alone leaves an offset
}

TEST(Autopilot, DepthKeepingReachesTheOrderedDepth) {
  Autopilot pilot(gains());
  pilot.order_depth(0, 90);
  PitchPlant plant;
  Real plane = 0, max_pitch = 0;
  const Real dt = 1.0 / 64;
  for (int k = 0; k * dt < 400; ++k) {
    const AutopilotOutput out = pilot.update(k * dt, plant.measured(plane));
    plane = out.stern_planes;
    EXPECT_LE(std::abs(out.pitch_command), gains().max_pitch_command + 1e-15);
    EXPECT_LE(std::abs(plane), gains().stern_plane_limit + 1e-15);
    const Real theta_rate = plant.rate(plane);
    plant.depth += dt * (-plant.speed * std::sin(plant.theta));
    plant.theta += dt * theta_rate;
    max_pitch = std::max(max_pitch, plant.theta);
  }
  std::printf(
      "depth keeping 100 -> 90 m: final depth %.6f m, pitch %.3e rad, peak pitch %.2f deg\n",
      plant.depth, plant.theta, max_pitch / deg);
  EXPECT_NEAR(plant.depth, 90, 1e-3);
  EXPECT_NEAR(plant.theta, 0, 1e-4);  // level at the new depth, disturbance trimmed out
  EXPECT_GT(max_pitch, 0);            // rose bow up
}

TEST(Autopilot, ReactionDelayShiftsTheResponse) {
  AutopilotOptions o = gains();
  // Order at 1 s; the trim disturbance arrives when the autopilot acts, so a
  // run without delay and one with 2 s of delay differ only by the shift.
  const std::vector<Real> prompt = run_pitch(o, 1, 1, 30);
  o.reaction_delay = 2;
  const std::vector<Real> delayed = run_pitch(o, 1, 3, 32);
  const std::size_t shift = 2 * 64;
  Real worst = 0;
  for (std::size_t k = 0; k < prompt.size(); ++k)
    worst = std::max(worst, std::abs(delayed[k + shift] - prompt[k]));
  std::printf("reaction delay 2 s: max |theta_delayed(t + 2) - theta(t)| = %.3e rad\n", worst);
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(std::abs(prompt[3 * 64] - delayed[3 * 64]), 1e-2);  // the delay does matter
}

TEST(Autopilot, HeadingErrorWrapsAndOutputsAreClipped) {
  Autopilot pilot(gains());
  pilot.order_heading(0, 179 * deg);
  AutopilotMeasurement m;
  m.heading = -179 * deg;  // 2° to port of the order, not 358° to starboard
  const AutopilotOutput out = pilot.update(0, m);
  // Error −2°: demand −2° (P only at the first call), rudder = −demand.
  EXPECT_NEAR(out.rudder, 2 * deg, 1e-12);
  EXPECT_EQ(out.stern_planes, 0.0);  // no vertical order: idle
  // A huge pitch error saturates the planes.
  Autopilot p2(gains());
  p2.order_pitch(0, 30 * deg);
  AutopilotMeasurement level;
  level.pitch = -30 * deg;
  EXPECT_NEAR(p2.update(0, level).stern_planes, -gains().stern_plane_limit, 1e-15);
  AutopilotOptions bad = gains();
  bad.reaction_delay = -1;
  EXPECT_THROW(Autopilot{bad}, InputError);
  bad = gains();
  bad.rudder_sign = 0.5;
  EXPECT_THROW(Autopilot{bad}, InputError);
}

}  // namespace
}  // namespace oversea
