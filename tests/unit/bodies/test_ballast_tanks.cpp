// Ballast blowing (seed A.9–A.11): air and water per tank against the seed's
// formula evaluated by hand, mass and CG monotonic, tanks never below empty,
// the depth extrapolation of the schedule, and use by the integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "bodies/BallastTanks.hpp"
#include "bodies/Bdf2PredictorCorrector.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real d = 8;  // hull diameter of the study's submarine [m]

// A 70 m, ≈3000 t submarine with four MBTs, the forward ones the largest
// (seed A.3); tanks span the hull from −0.45 d to +0.45 d as the seed assumes.
BallastTanksOptions rising_submarine() {
  BallastTanksOptions o;
  o.dry.mass = 2.7e6;
  o.dry.inertia = Vec3(1.2e7, 8.0e8, 8.0e8).asDiagonal();
  o.dry.volume = 3.0e6 / o.dry.density;
  o.dry.centre_of_buoyancy = Vec3(0, 0, -0.3);
  for (const auto& [volume, x] :
       {std::pair{90.0, 25.0}, {90.0, 20.0}, {60.0, -20.0}, {60.0, -25.0}})
    o.tanks.push_back({volume, Vec3(x, 0, 0), 0.9 * d, 1.0});
  o.reservoir_air_mass = 1500;
  o.blowing_constant = 0.1;
  o.blow_start_time = 0;
  return o;
}

// The seed's A.9–A.11 as printed (with 0.45 d and 0.9 d), for tank centroid x.
Real seed_air_fraction(const BallastTanksOptions& o, Real x, Real t, Real z0, Real theta) {
  const Real rho = o.dry.density, g = o.dry.gravity;
  Real vt = 0;
  for (const BallastTank& tank : o.tanks)
    vt += tank.volume;
  const Real a1 = (-o.atmospheric_pressure -
                   rho * g * (z0 - x * std::sin(theta) - 0.45 * d * std::cos(theta))) /
                  (1.8 * rho * g * d * std::cos(theta));
  const Real a2 = o.reservoir_air_mass * o.gas_constant * o.air_temperature *
                  (1 - std::exp(-o.blowing_constant * (t - o.blow_start_time))) /
                  (0.9 * rho * g * d * vt * std::cos(theta));
  return a1 + std::sqrt(a1 * a1 + a2);
}

TEST(BallastTanks, AirAndWaterFollowA9AtSampleTimes) {
  const BallastTanksOptions o = rising_submarine();
  const BallastTanks tanks(o);
  for (const Real theta : {0.0, 20 * std::numbers::pi / 180}) {
    for (const Real t : {0.0, 1.0, 5.0, 10.0, 30.0}) {
      for (std::size_t i = 0; i < o.tanks.size(); ++i) {
        const Real x = o.tanks[i].centroid.x();
        const Real expected = std::min<Real>(seed_air_fraction(o, x, t, 100, theta), 1);
        EXPECT_NEAR(tanks.air_fraction(i, t, 100, theta), expected, 1e-12)
            << "t = " << t << " tank " << i;
        EXPECT_NEAR(tanks.water_mass(i, t, 100, theta),
                    o.dry.density * o.tanks[i].volume * (1 - expected), 1e-6);
      }
    }
  }
  // Sample values for the record (depth 100 m, level).
  const Real m0 = tanks.mass_properties(0, 100, 0).mass;
  const Real m10 = tanks.mass_properties(10, 100, 0).mass;
  std::printf("blown at 100 m: air fraction %.6f at 10 s, mass %.1f kg -> %.1f kg\n",
              tanks.air_fraction(0, 10, 100, 0), m0, m10);
  EXPECT_NEAR(m0, 2.7e6 + 1025 * 300, 1e-6);  // all four tanks full before blowing
  EXPECT_NEAR(tanks.delivered_air(10), 1500 * (1 - std::exp(-1.0)), 1e-9);
  // The pitched-up forward tanks are shallower, so they blow more.
  const Real theta = 20 * std::numbers::pi / 180;
  EXPECT_GT(tanks.air_fraction(0, 10, 100, theta), tanks.air_fraction(3, 10, 100, theta));
}

TEST(BallastTanks, MassAndCgMonotonicAndNeverBelowEmpty) {
  BallastTanksOptions o = rising_submarine();
  o.reservoir_air_mass = 4000;  // enough to empty the tanks near the surface
  const BallastTanks tanks(o);
  Real mass = INFINITY, xg = INFINITY;
  bool emptied = false;
  for (int k = 0; k <= 600; ++k) {
    const Real t = 0.1 * k;
    const Real depth = 100 - 1.6 * t;  // rising to the surface in ~60 s
    // Level: every tank has the same air fraction, so the water's centroid
    // stays put and the CG moves monotonically towards the dry CG (aft: the
    // forward tanks are the larger). Pitched up, the shallower forward tanks
    // empty first and the CG moves aft, then forward again.
    const MassProperties p = tanks.mass_properties(t, std::max<Real>(depth, 2), 0);
    EXPECT_LE(p.mass, mass) << t;
    EXPECT_LE(p.centre_of_gravity.x(), xg) << t;
    EXPECT_GE(p.mass, o.dry.mass - 1e-6);
    for (std::size_t i = 0; i < o.tanks.size(); ++i) {
      const Real f = tanks.air_fraction(i, t, std::max<Real>(depth, 2), 0.2);  // pitched too
      EXPECT_GE(f, 0);
      EXPECT_LE(f, 1);
    }
    p.validate("ballast");
    mass = p.mass;
    xg = p.centre_of_gravity.x();
    emptied = emptied || std::abs(p.mass - o.dry.mass) < 1e-9;
  }
  EXPECT_TRUE(emptied);  // reached empty, and stayed at the dry mass
  EXPECT_NEAR(tanks.mass_properties(1000, 2, 0).mass, o.dry.mass, 1e-9);
  // Not blown: nothing changes.
  BallastTanksOptions idle = rising_submarine();
  idle.blow_start_time = INFINITY;
  EXPECT_NEAR(BallastTanks(idle).mass_properties(50, 100, 0).mass, 2.7e6 + 1025 * 300, 1e-6);
}

TEST(BallastTanks, CgDropsAndInertiaFollowsParallelAxis) {
  BallastTanksOptions o = rising_submarine();
  o.tanks.resize(1);
  o.tanks[0].centroid = Vec3(25, 1, 0.5);
  const BallastTanks tanks(o);
  const Real t = 5, depth = 100;
  const Real f = tanks.air_fraction(0, t, depth, 0);
  const Real m = 1025 * 90 * (1 - f);
  ASSERT_GT(f, 0.1);
  ASSERT_LT(f, 0.9);
  const Vec3 r(25, 1, 0.5 + 0.5 * 0.9 * d * f);  // water fills the lower part
  const MassProperties p = tanks.mass_properties(t, depth, 0);
  EXPECT_NEAR(p.mass, 2.7e6 + m, 1e-6);
  EXPECT_LT((p.centre_of_gravity - m * r / p.mass).norm(), 1e-12);
  const Mat3 expected =
      o.dry.inertia + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  EXPECT_LT((p.inertia - expected).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(BallastTanks, PartlyFilledTankLosesWaterOnlyBeyondItsAirSpace) {
  BallastTanksOptions o = rising_submarine();
  o.tanks[0].initial_fill = 0.5;
  const BallastTanks tanks(o);
  for (const Real t : {1.0, 5.0, 60.0}) {
    const Real f = tanks.air_fraction(0, t, 20, 0);
    EXPECT_NEAR(tanks.water_mass(0, t, 20, 0), 1025 * 90 * std::min(0.5, 1 - f), 1e-6);
  }
}

TEST(BallastTanks, ScheduleExtrapolatesDepthAndFeedsTheIntegrator) {
  BallastTanks tanks(rising_submarine());
  tanks.update(2, 100, -1.5, 0.1, 0.02);
  const MassProperties a = tanks.mass_properties(4);
  const MassProperties b = tanks.mass_properties(4, 97, 0.14);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.centre_of_gravity, b.centre_of_gravity);
  // A body in the integrator sees the mass at the new time level.
  tanks.update(0, 100, 0, 0, 0);
  IntegratorOptions io;
  Bdf2PredictorCorrector body("sub", tanks.schedule(), DofMask::surge_heave_pitch(), io);
  BodyState s;
  s.position.z() = 100;
  body.initialise(0, s);
  const LoadFunction no_load = [](Real, const BodyState&) { return Vec6::Zero(); };
  body.advance(0.5, no_load);
  EXPECT_EQ(body.mass_properties().mass, tanks.mass_properties(0.5, 100, 0).mass);
  EXPECT_LT(body.mass_properties().mass, 2.7e6 + 1025 * 300);
  EXPECT_LT(body.state().velocity(2), 0);  // lighter than its buoyancy: rises
}

TEST(BallastTanks, RejectsBadOptionsNamingThem) {
  BallastTanksOptions o = rising_submarine();
  o.tanks[2].initial_fill = 1.5;
  try {
    BallastTanks t(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tank 2: initial_fill"), std::string::npos) << e.what();
  }
  o = rising_submarine();
  o.blowing_constant = 0;
  EXPECT_THROW(BallastTanks{o}, InputError);
  o = rising_submarine();
  o.tanks.clear();
  EXPECT_THROW(BallastTanks{o}, InputError);
}

}  // namespace
}  // namespace oversea
