// A submarine's subsystems on their own (what CFD bodies carry): absent
// ones add nothing, the mass is the body's without tanks, the loads are the
// planes' and the propeller's, and controllers may not share a plane.
#include "bodies/SubmarineSubsystems.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;

SubmarineSubsystemsOptions bare() {
  SubmarineSubsystemsOptions o;
  o.mass.mass = 1000;
  o.mass.inertia = Mat3::Identity() * 100;
  o.mass.volume = 1;
  o.stern_plane_actuator = o.rudder_actuator = o.bow_plane_actuator =
      SubmarineSubsystemsOptions::prompt_actuator(-30 * deg, 30 * deg);
  o.speed_actuator = SubmarineSubsystemsOptions::prompt_actuator(0, 10);
  return o;
}

BodyState ahead(Real u) {
  BodyState s;
  s.velocity(0) = u;
  return s;
}

TEST(SubmarineSubsystems, AbsentSubsystemsAddNothing) {
  const SubmarineSubsystems sub(bare(), "sub", 0, ahead(3));
  EXPECT_EQ(sub.load(1, ahead(3)), Vec6::Zero());
  EXPECT_EQ(sub.mass_schedule()(5).mass, 1000);  // no tanks: the body's mass
  EXPECT_EQ(sub.propeller_revolutions(1), 0);
  EXPECT_EQ(sub.ballast(), nullptr);
  EXPECT_TRUE(sub.zig_zag_switch_times().empty());
}

TEST(SubmarineSubsystems, LoadIsThePlanesAndThePropellers) {
  SubmarineSubsystemsOptions o = bare();
  ControlSurfaceOptions& c = o.control_surfaces.emplace();
  c.length = 10;
  c.M_deltas = -0.002;
  c.Z_deltas = -0.005;
  PropellerOptions& p = o.propeller.emplace();
  p.diameter = 1;
  p.thrust_coefficients = {0.4};
  p.torque_coefficients = {0.05};
  p.self_propulsion_advance_ratio = 1;
  o.stern_planes = CommandSchedule(0, {{0, 10 * deg}});
  o.commanded_speed = CommandSchedule(3);
  const SubmarineSubsystems sub(o, "sub", 0, ahead(3));
  const Real t = 2;  // the prompt actuator has long arrived
  const Vec6 expected = ControlSurfaceLoads(c).load(ahead(3).velocity, sub.deflections(t)) +
                        Propeller(p).load(ahead(3).velocity, 3);
  EXPECT_NEAR((sub.load(t, ahead(3)) - expected).norm(), 0, 1e-9 * expected.norm());
  EXPECT_NEAR(sub.deflections(t).stern_planes, 10 * deg, 1e-9);
  EXPECT_EQ(sub.propeller_revolutions(t), 3.0);  // u_c / (J_bs D)
}

TEST(SubmarineSubsystems, SpeedOrdersReachTheSpeedActuatorAfterTheDelay) {
  SubmarineSubsystemsOptions o = bare();
  AutopilotOptions a;
  a.reaction_delay = 2;
  o.autopilot = a;
  o.autopilot_orders = {{5, AutopilotOrder::Kind::speed, 6}};
  o.commanded_speed = CommandSchedule(3);
  SubmarineSubsystems sub(o, "sub", 0, ahead(3));
  for (Real t = 0; t < 7; t += 0.5) {
    sub.steer(t, ahead(3));
    EXPECT_EQ(sub.commanded_speed(t + 0.25), 3) << t;
  }
  sub.steer(7, ahead(3));
  EXPECT_NEAR(sub.commanded_speed(8), 6, 1e-9);  // the prompt actuator follows at once
  // A speed schedule that goes on after the autopilot takes the speed is refused.
  o.commanded_speed = CommandSchedule(3, {{10, 4}});
  EXPECT_THROW(SubmarineSubsystems(o, "sub", 0, ahead(3)), InputError);
}

TEST(SubmarineSubsystems, ControllersMayNotShareAPlane) {
  SubmarineSubsystemsOptions o = bare();
  o.autopilot = AutopilotOptions{};
  o.autopilot_orders = {{0, AutopilotOrder::Kind::pitch, 0.1}};
  o.zig_zag = ZigZagOptions{0.2, 0.1, 5, -1};
  EXPECT_THROW(SubmarineSubsystems(o, "sub", 0, ahead(3)), InputError);
  o.zig_zag.reset();
  o.autopilot.reset();
  EXPECT_THROW(SubmarineSubsystems(o, "sub", 0, ahead(3)), InputError);  // orders, no autopilot
  o.mass.mass = -1;
  o.autopilot_orders.clear();
  EXPECT_THROW(SubmarineSubsystems(o, "sub", 0, ahead(3)), InputError);
}

}  // namespace
}  // namespace oversea
