// A grid's prescribed motion from its case section: where it carries points
// placed at t = 0, how fast a material point moves, and bad input refused.
#include "sim/GridMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/CaseFile.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

GridMotion motion_from(const std::string& yaml, const Vec3& translation = Vec3::Zero()) {
  const CaseDocument doc = CaseDocument::parse(yaml, "case.yaml");
  return read_grid_motion(doc.root().section("motion"), translation);
}

TEST(GridMotion, HarmonicTurnAboutTheCentre) {
  // A quarter of a turn's amplitude after a quarter period, about (1, 2, 0).
  const GridMotion m = motion_from(
      "motion: {type: harmonic, centre: [1, 2, 0], frequency: 0.25, rotation_axis: [0, 0, 1], "
      "rotation_amplitude_deg: 90}\n");
  const RigidTransform d = m.displacement(1.0);
  EXPECT_NEAR((d.apply_to_point(Vec3(1, 2, 0)) - Vec3(1, 2, 0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((d.apply_to_point(Vec3(2, 2, 0)) - Vec3(1, 3, 0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((m.displacement(0.0).apply_to_point(Vec3(5, -1, 3)) - Vec3(5, -1, 3)).norm(), 0.0,
              1e-14);
  // At t = 0 the angle is 0 and its rate (π/2)(2π·0.25) = π²/4 rad/s: the point
  // one metre out along x moves along +y at that speed.
  EXPECT_NEAR((m.point_velocity(Vec3(2, 2, 0), 0.0) - Vec3(0, pi * pi / 4, 0)).norm(), 0.0, 1e-13);
}

TEST(GridMotion, PointVelocityIsTheRateOfItsPosition) {
  const GridMotion m = motion_from(
      "motion: {type: harmonic, amplitude: [0.3, -0.2, 0.1], frequency: 0.7, phase_deg: 30, "
      "rotation_axis: [1, 1, 0], rotation_amplitude_deg: 25, rotation_phase_deg: -40}\n",
      Vec3(4, 0, -1));
  EXPECT_EQ(m.centre, Vec3(4, 0, -1));  // the grid's translation by default
  const Vec3 x0(4.5, 0.3, -1.2);
  for (Real t : {0.0, 0.4, 1.9}) {
    const Real h = 1e-6;
    const Vec3 rate =
        (m.displacement(t + h).apply_to_point(x0) - m.displacement(t - h).apply_to_point(x0)) /
        (2 * h);
    EXPECT_NEAR((m.point_velocity(x0, t) - rate).norm(), 0.0, 1e-7) << t;
  }
}

TEST(GridMotion, ConstantVelocityAndBadInput) {
  const GridMotion m = motion_from(
      "motion: {type: constant-velocity, velocity: [2, 0, 0], "
      "angular_velocity_deg: [0, 0, 0]}\n");
  EXPECT_NEAR((m.displacement(3.0).translation - Vec3(6, 0, 0)).norm(), 0.0, 1e-14);
  EXPECT_THROW(motion_from("motion: {type: spin, frequency: 1}\n"), InputError);
  EXPECT_THROW(motion_from("motion: {type: harmonic, frequency: -1}\n"), InputError);
  EXPECT_THROW(motion_from("motion: {type: harmonic, frequency: 1, rotation_axis: [0, 0, 0], "
                           "rotation_amplitude_deg: 5}\n"),
               InputError);
  EXPECT_THROW(motion_from("motion: {type: harmonic, frequency: 1, speed: 3}\n"), InputError);
  EXPECT_THROW(motion_from("motion: {type: constant-velocity}\n"), InputError);
}

}  // namespace
}  // namespace oversea
