// A body in the time loop: prescribed, free, and held then released.
#include <gtest/gtest.h>

#include <stdexcept>

#include "BodyTestSupport.hpp"
#include "bodies/ConstantVelocityMotion.hpp"
#include "bodies/RigidBody.hpp"
#include "bodies/SpeedRampMotion.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

// 1 % heavy body running at 3 m/s, no hydrodynamic load: sinks once free.
MassProperties heavy_body() {
  MassProperties p = test::neutral_body(1000, Vec3(200, 2000, 2000));
  p.volume = 0.99 * p.mass / p.density;
  return p;
}

TEST(RigidBody, HoldThenReleaseSwitchesAtTheReleaseTime) {
  BodyState start;
  start.position = Vec3(0, 0, 50);
  start.velocity(0) = 3;
  const auto motion = std::make_shared<ConstantVelocityMotion>(0.0, start);
  const Real release = 1.0, dt = 0.125;  // steps end exactly on the release time
  RigidBody body("sub", constant_mass(heavy_body()), DofMask(), test::tight_options("newton"),
                 MotionSchedule::hold_then_release(motion, release));
  body.initialise(0.0);
  EXPECT_EQ(body.mode(), MotionMode::prescribed);
  const LoadFunction no_load = [](Real, const BodyState&) { return Vec6::Zero(); };
  int prescribed_steps = 0;
  while (body.time() < release) {
    const CorrectorReport r = body.advance(dt, no_load);
    EXPECT_EQ(body.mode(), MotionMode::prescribed);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.iteration, 1);
    EXPECT_LT((body.state().position - motion->state_at(body.time()).position).norm(), 1e-12);
    ++prescribed_steps;
  }
  EXPECT_EQ(prescribed_steps, 8);
  EXPECT_EQ(body.state().velocity(2), 0.0);
  // First free step: the net weight accelerates it downwards, surge continues.
  body.advance(dt, no_load);
  EXPECT_EQ(body.mode(), MotionMode::free);
  const Real g_net = 0.01 * heavy_body().gravity;
  EXPECT_NEAR(body.state().acceleration(2), g_net, 1e-9);
  EXPECT_NEAR(body.state().velocity(0), 3, 1e-12);
  EXPECT_NEAR(body.state().velocity(2), g_net * dt, 1e-12);  // BDF1 restart: exact
  // Then BDF2: velocity exact for constant acceleration; depth off by the
  // start-up step's O(Δt²) error, which settles at ¾ g Δt² (error recursion
  // e_{n+1} = 4/3 e_n − 1/3 e_{n−1}, e_0 = 0, e_1 = ½ g Δt²).
  for (int i = 0; i < 30; ++i)
    body.advance(dt, no_load);
  const Real t_free = body.time() - release;
  EXPECT_NEAR(body.state().velocity(2), g_net * t_free, 1e-9);
  EXPECT_NEAR(body.state().position.z() - (50 + 0.5 * g_net * t_free * t_free),
              0.75 * g_net * dt * dt, 1e-9);
  EXPECT_NEAR(body.state().position.x(), 3 * body.time(), 1e-9);
}

TEST(RigidBody, PrescribedStepsThroughTheDriverSequence) {
  SpeedRampOptions o;
  o.initial_speed = 0;
  o.final_speed = 7;
  o.duration = 10;
  const auto ramp = std::make_shared<SpeedRampMotion>(o);
  RigidBody tanker("tanker", constant_mass(heavy_body()), DofMask(), IntegratorOptions{},
                   MotionSchedule::prescribed(ramp));
  tanker.initialise(0.0, BodyState{});  // state ignored: prescribed at t = 0
  for (int i = 0; i < 20; ++i) {
    const BodyState& predicted = tanker.predict(1.0);
    EXPECT_NEAR(tanker.time(), i + 1.0, 1e-12);
    EXPECT_EQ(predicted.velocity(0), ramp->state_at(i + 1.0).velocity(0));
    const CorrectorReport r = tanker.correct(Vec6::Constant(1e6));  // loads ignored
    EXPECT_FALSE(tanker.wants_more_correctors(r));
    tanker.accept_step();
  }
  EXPECT_NEAR(tanker.state().position.x(), 35 + 70, 1e-9);
  EXPECT_EQ(tanker.name(), "tanker");
  EXPECT_THROW(tanker.accept_step(), std::logic_error);
}

TEST(RigidBody, FreeBodyAndMissingInitialState) {
  RigidBody free_body("sub", constant_mass(heavy_body()), DofMask(), test::tight_options("newton"));
  EXPECT_THROW(free_body.initialise(0.0), InputError);
  free_body.initialise(0.0, BodyState{});
  EXPECT_EQ(free_body.mode(), MotionMode::free);
  const LoadFunction no_load = [](Real, const BodyState&) { return Vec6::Zero(); };
  for (int i = 0; i < 4; ++i)
    free_body.advance(0.25, no_load);
  // BDF1 start-up then BDF2: z = ½ g t² + (40/54) g Δt² after 4 steps.
  const Real g_net = 0.01 * heavy_body().gravity;
  EXPECT_NEAR(free_body.state().velocity(2), g_net, 1e-12);
  EXPECT_NEAR(free_body.state().position.z(), 0.5 * g_net + 40.0 / 54.0 * g_net * 0.0625, 1e-12);
  EXPECT_THROW(free_body.predict(0), InputError);
  EXPECT_EQ(free_body.integrator().mass_properties().mass, 1000);
}

// A free body stopped between steps and restored from its checkpoint into a
// body built afresh goes on exactly as the one that was never stopped, BDF2
// history and all; so does one stopped while still held.
void check_checkpoint_continues_bit_for_bit(int stop_after) {
  BodyState start;
  start.position = Vec3(0, 0, 50);
  start.velocity(0) = 3;
  const auto motion = std::make_shared<ConstantVelocityMotion>(0.0, start);
  const Real dt = 0.125;
  auto make = [&] {
    return RigidBody("sub", constant_mass(heavy_body()), DofMask(), test::tight_options("newton"),
                     MotionSchedule::hold_then_release(motion, 0.5));
  };
  // A load that depends on the state, so the correctors have work to do.
  const LoadFunction drag = [](Real, const BodyState& s) {
    Vec6 f = Vec6::Zero();
    f(2) = -400 * s.velocity(2);
    return f;
  };
  RigidBody straight = make();
  straight.initialise(0.0);
  for (int i = 0; i < stop_after; ++i)
    straight.advance(dt, drag);
  BinaryWriter out;
  straight.write_checkpoint(out);
  RigidBody restored = make();
  restored.initialise(0.0);
  BinaryReader in(out.bytes(), "test");
  restored.read_checkpoint(in);
  in.expect_end();
  EXPECT_EQ(restored.mode(), straight.mode());
  EXPECT_EQ(restored.time(), straight.time());
  for (int i = 0; i < 12; ++i) {
    straight.advance(dt, drag);
    restored.advance(dt, drag);
    EXPECT_EQ(restored.state().position, straight.state().position) << "step " << i;
    EXPECT_EQ(restored.state().velocity, straight.state().velocity) << "step " << i;
    EXPECT_EQ(restored.state().attitude.coeffs(), straight.state().attitude.coeffs());
  }
  EXPECT_EQ(straight.mode(), MotionMode::free);
  EXPECT_GT(straight.state().velocity(2), 0.05);  // it did sink: the test saw free steps
}

TEST(RigidBody, CheckpointWhileFreeContinuesBitForBit) {
  check_checkpoint_continues_bit_for_bit(7);
}

TEST(RigidBody, CheckpointWhileHeldContinuesBitForBit) {
  check_checkpoint_continues_bit_for_bit(2);
}

TEST(RigidBody, CheckpointIsRefusedMidStepAndNamesTheBodyWhenMalformed) {
  RigidBody body("sub", constant_mass(heavy_body()), DofMask(), test::tight_options("newton"));
  BodyState start;
  start.position = Vec3(0, 0, 50);
  body.initialise(0.0, start);
  body.predict(0.1);
  BinaryWriter out;
  EXPECT_THROW(body.write_checkpoint(out), std::logic_error);
  body.correct(Vec6::Zero());
  body.accept_step();
  body.write_checkpoint(out);
  std::string bytes = out.bytes();
  bytes.resize(bytes.size() / 2);
  BinaryReader in(bytes, "cp.bin");
  try {
    body.read_checkpoint(in);
    FAIL() << "a truncated record was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cp.bin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oversea
