// Harmonic oscillation: the Dütsch et al. (1998) in-line cylinder motion,
// a pitching-and-heaving body whose velocities and accelerations are the
// exact derivatives of its pose, and bad specifications refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "MotionConsistency.hpp"
#include "bodies/HarmonicMotion.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

using test::expect_consistent;

TEST(HarmonicMotion, DutschInLineOscillation) {
  // KC = U_max T / D = 5, Re = U_max D / ν = 100 with D = 1, U_max = 1:
  // x(t) = −A sin(2π f t), A = U_max / (2π f), f = U_max / (KC D).
  const Real f = 1.0 / 5.0, amplitude = 1.0 / (2 * pi * f);
  HarmonicMotionSpec spec;
  spec.amplitude = Vec3(-amplitude, 0, 0);
  spec.frequency = f;
  const HarmonicMotion m(spec);
  const BodyState start = m.state_at(0.0);
  EXPECT_NEAR(start.position.norm(), 0.0, 1e-15);
  EXPECT_NEAR(start.velocity[0], -1.0, 1e-15);  // u = −U_max cos(2πft)
  const BodyState quarter = m.state_at(1.25);   // a quarter period
  EXPECT_NEAR(quarter.position.x(), -amplitude, 1e-14);
  EXPECT_NEAR(quarter.velocity[0], 0.0, 1e-14);
  EXPECT_NEAR(quarter.acceleration[0], amplitude * std::pow(2 * pi * f, 2), 1e-14);
  EXPECT_NEAR(m.state_at(5.0).position.norm(), 0.0, 1e-14);  // one period
  for (Real t : {0.3, 2.0, 4.4})
    expect_consistent(m, t, 1e-8);
}

TEST(HarmonicMotion, CombinedHeaveAndPitchIsConsistent) {
  HarmonicMotionSpec spec;
  spec.mean.position = Vec3(10.0, -2.0, 5.0);
  spec.mean.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  spec.amplitude = Vec3(0.0, 0.0, 0.3);
  spec.frequency = 0.5;
  spec.phase = 0.2;
  spec.rotation_axis = Vec3(0.0, 2.0, 0.0);  // normalised to the body y axis
  spec.rotation_amplitude = 0.1;
  spec.rotation_phase = pi / 2;
  spec.start_time = 1.0;
  const HarmonicMotion m(spec);
  // At t0 the pitch is at its maximum and its rate zero.
  const BodyState s = m.state_at(1.0);
  const Eigen::AngleAxisd relative(spec.mean.attitude.conjugate() * s.attitude);
  EXPECT_NEAR(relative.angle(), 0.1, 1e-14);
  EXPECT_NEAR(s.velocity[4], 0.0, 1e-14);
  for (Real t : {0.0, 1.3, 2.7, 3.9})
    expect_consistent(m, t, 1e-7);
}

TEST(HarmonicMotion, BadSpecificationsAreRefused) {
  HarmonicMotionSpec spec;
  spec.amplitude = Vec3(1, 0, 0);
  spec.frequency = 0.0;
  EXPECT_THROW(HarmonicMotion{spec}, InputError);
  spec.frequency = std::nan("");
  EXPECT_THROW(HarmonicMotion{spec}, InputError);
  spec.frequency = 1.0;
  spec.rotation_axis = Vec3::Zero();
  spec.rotation_amplitude = 0.1;
  EXPECT_THROW(HarmonicMotion{spec}, InputError);
  spec.rotation_amplitude = 0.0;
  spec.amplitude = Vec3(std::numeric_limits<Real>::infinity(), 0, 0);
  EXPECT_THROW(HarmonicMotion{spec}, InputError);
}

}  // namespace
}  // namespace oversea
