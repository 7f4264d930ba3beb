// Control-surface loads (seed A.1–A.3) against hand calculations: lift
// linear in δ and u², drag quadratic, no roll moment, clipping and the stall
// plateau, and option checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/ControlSurfaceLoads.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;

// SUBOFF Z'_δs, M'_δs (Roddy 1990, reference/suboff_coefficients.csv);
// rudder and drag coefficients illustrative (not in the CSV).
ControlSurfaceOptions submarine_planes() {
  ControlSurfaceOptions o;
  o.length = 70;
  o.Z_deltas = -0.005603;
  o.M_deltas = -0.002409;
  o.Y_deltar = 0.01241;
  o.N_deltar = -0.00624;
  o.X_deltas_deltas = -0.002;
  o.X_deltar_deltar = -0.002;
  return o;
}

TEST(ControlSurfaceLoads, MatchHandCalculationOfA1ToA3) {
  const ControlSurfaceLoads planes(submarine_planes());
  Vec6 s = Vec6::Zero();
  s(0) = 6;
  s(2) = 0.3;  // w and the rates do not enter A.1–A.3
  s(4) = 0.02;
  const Vec6 f = planes.load(s, {-20 * deg, 5 * deg, 0});
  // ½ρL²u² = 0.5 · 1025 · 70² · 6² = 90 405 000 N.
  EXPECT_NEAR(f(2), 176815.54184434898, 1e-6);   // Z = q Z'δs δs
  EXPECT_NEAR(f(4), 5321507.196361336, 1e-5);    // M = q L M'δs δs
  EXPECT_NEAR(f(1), 97906.51768197262, 1e-6);    // Y = q Y'δr δr
  EXPECT_NEAR(f(5), -3446056.9640197945, 1e-5);  // N = q L N'δr δr
  EXPECT_NEAR(f(0), -23408.09716044478, 1e-6);   // X = q (X'δsδs δs² + X'δrδr δr²)
  EXPECT_EQ(f(3), 0.0);                          // '+' tail: no roll moment
  // Lift ∝ u²: half the speed, a quarter of the load.
  s(0) = 3;
  EXPECT_NEAR(planes.load(s, {-20 * deg, 5 * deg, 0})(2), 176815.54184434898 / 4, 1e-6);
}

TEST(ControlSurfaceLoads, ClipsToTheLimitAndHoldsLiftBeyondStall) {
  ControlSurfaceOptions o = submarine_planes();
  o.stall_angle = 25 * deg;
  o.stern_plane_limit = 30 * deg;
  const ControlSurfaceLoads planes(o);
  Vec6 s = Vec6::Zero();
  s(0) = 6;
  const Vec6 f = planes.load(s, {35 * deg, 0, 0});
  EXPECT_NEAR(f(2), -221019.42730543623, 1e-6);  // lift at the stall angle, 25°
  EXPECT_NEAR(f(0), -49570.08810447129, 1e-6);   // drag at the clipped 30°
  EXPECT_NEAR(planes.clipped({35 * deg, -40 * deg, 0}).stern_planes, 30 * deg, 1e-15);
  EXPECT_NEAR(planes.clipped({35 * deg, -40 * deg, 0}).rudder, -30 * deg, 1e-15);
  // Bow planes add to Z and M with their own coefficients.
  o.Z_deltab = -0.002;
  o.M_deltab = 0.001;
  const Vec6 fb = ControlSurfaceLoads(o).load(s, {0, 0, 10 * deg});
  EXPECT_NEAR(fb(2), 90405000.0 * -0.002 * 10 * deg, 1e-6);
  EXPECT_NEAR(fb(4), 90405000.0 * 70 * 0.001 * 10 * deg, 1e-5);
}

TEST(ControlSurfaceLoads, RejectsBadOptionsNamingThem) {
  ControlSurfaceOptions o = submarine_planes();
  o.X_deltas_deltas = 0.01;
  try {
    ControlSurfaceLoads p(o);
    FAIL() << "positive drag coefficient accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("X_deltas_deltas"), std::string::npos) << e.what();
  }
  o = submarine_planes();
  o.length = 0;
  EXPECT_THROW(ControlSurfaceLoads{o}, InputError);
  o = submarine_planes();
  o.stall_angle = 2;
  EXPECT_THROW(ControlSurfaceLoads{o}, InputError);
}

}  // namespace
}  // namespace oversea
