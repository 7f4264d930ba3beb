// A submarine's subsystems on their own (what CFD bodies carry): absent
// ones add nothing, the mass is the body's without tanks, the loads are the
// planes' and the propeller's, and controllers may not share a plane.
#include "bodies/SubmarineSubsystems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/Attitude.hpp"
#include "core/BinaryStream.hpp"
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

TEST(SubmarineSubsystems, CheckpointRestoresCommandsLoopsAndTanks) {
  SubmarineSubsystemsOptions o = bare();
  o.stern_plane_actuator = {2.0, 0.7, 5 * deg, -30 * deg, 30 * deg};
  BallastTanksOptions& b = o.ballast.emplace();
  b.dry = o.mass;
  b.dry.volume = 1.2;
  b.tanks = {{0.2, Vec3(1, 0, 0), 0.5, 1.0}};
  b.reservoir_air_mass = 2;
  b.blowing_constant = 0.1;
  b.blow_start_time = 0;
  o.autopilot = AutopilotOptions{};
  o.autopilot->heading = {1.0, 0.1, 0.5};
  o.autopilot_orders = {{0, AutopilotOrder::Kind::heading, 0.3},
                        {4, AutopilotOrder::Kind::speed, 5}};
  o.zig_zag = ZigZagOptions{10 * deg, 2 * deg, 1, -1};
  // A scripted motion: pitching and turning, rising slowly.
  auto state_at = [](Real t) {
    BodyState s;
    s.position = Vec3(3 * t, 0, 50 - 0.2 * t);
    s.velocity(0) = 3;
    s.attitude = quaternion_from_euler({0.05 * t, 0.04 * std::sin(t), 0});
    return s;
  };
  SubmarineSubsystems straight(o, "sub", 0, state_at(0));
  SubmarineSubsystems restarted(o, "sub", 0, state_at(0));
  const Real dt = 0.1;
  for (int i = 0; i < 60; ++i) {
    straight.steer(i * dt, state_at(i * dt));
    straight.after_step((i + 1) * dt, state_at((i + 1) * dt));
    if (i == 29) {
      BinaryWriter w;
      straight.write_checkpoint(w);
      BinaryReader r(w.bytes(), "test");
      restarted.read_checkpoint(r);
      r.expect_end();
    }
    if (i >= 30) {
      restarted.steer(i * dt, state_at(i * dt));
      restarted.after_step((i + 1) * dt, state_at((i + 1) * dt));
      const Real t = (i + 0.5) * dt;
      EXPECT_EQ(straight.deflections(t).stern_planes, restarted.deflections(t).stern_planes);
      EXPECT_EQ(straight.deflections(t).rudder, restarted.deflections(t).rudder);
      EXPECT_EQ(straight.commanded_speed(t), restarted.commanded_speed(t));
      EXPECT_EQ(straight.mass_schedule()(t).mass, restarted.mass_schedule()(t).mass);
    }
  }
  EXPECT_FALSE(straight.zig_zag_switch_times().empty());  // the zig-zag did reverse
  EXPECT_EQ(straight.zig_zag_switch_times(), restarted.zig_zag_switch_times());
  EXPECT_NEAR(straight.commanded_speed(6), 5, 1e-6);  // the speed order after the restart
  // Subsystems of another kind refuse it.
  SubmarineSubsystemsOptions other = bare();
  SubmarineSubsystems different(other, "sub", 0, state_at(0));
  BinaryWriter w;
  straight.write_checkpoint(w);
  BinaryReader r(w.bytes(), "test");
  EXPECT_THROW(different.read_checkpoint(r), InputError);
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
