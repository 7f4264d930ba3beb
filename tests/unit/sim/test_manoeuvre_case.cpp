// A fast-mode case read from its sections: the shipped boat included and
// the SUBOFF table read through it, degrees made radians, schedules,
// autopilot orders and the zig-zag; bad input refused with its place.
#include "sim/ManoeuvreCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/CaseFile.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real degree = std::numbers::pi / 180;
const std::filesystem::path cases = std::filesystem::path(OVERSEA_SOURCE_DIR) / "cases/submarine";

ManoeuvreCase read(const std::string& file, const std::vector<std::string>& sets = {}) {
  const CaseDocument doc = CaseDocument::load(cases / file, sets);
  const CaseSection root = doc.root();
  EXPECT_TRUE(is_fast_mode(root));
  return read_manoeuvre_case(root, cases);  // name, description, output: the command's
}

std::string input_error(const std::string& file, const std::vector<std::string>& sets) {
  try {
    read(file, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(ManoeuvreCase, ReadsTheRisingRunAndTheBoatItIncludes) {
  const ManoeuvreCase mc = read("rising-s1.yaml");
  EXPECT_EQ(mc.kind, ManoeuvreKind::rising);
  EXPECT_TRUE(mc.initial_roll_at_equilibrium);
  EXPECT_EQ(mc.dt, 0.05);
  EXPECT_EQ(mc.initial.position, Vec3(0, 0, 100));
  EXPECT_EQ(mc.initial.velocity(0), 3);
  const FastManoeuvreOptions& o = mc.options;
  // From the table (Roddy's Config 1 and 2), mirrored, and the case's values.
  const auto& c = o.hydrodynamics.coefficients;
  EXPECT_EQ(c.at("Z_w"), -0.01391);
  EXPECT_EQ(c.at("Y_v"), -0.027834);  // horizontal_configuration: Config 2
  EXPECT_EQ(c.at("Y_r"), 0.007545);   // mirrored: −Z_q
  EXPECT_EQ(c.at("K_v"), -0.00348);   // values: the STR-like sail's estimate
  EXPECT_EQ(o.hydrodynamics.length, 70);
  EXPECT_EQ(o.subsystems.control_surfaces->M_deltas, -0.002409);
  EXPECT_NEAR(o.subsystems.control_surfaces->rudder_limit, 35 * degree, 1e-15);
  EXPECT_EQ(o.subsystems.ballast->tanks.size(), 4u);
  EXPECT_EQ(o.subsystems.ballast->blow_start_time,
            0);  // the case's, merged into the boat's ballast
  EXPECT_NEAR(o.subsystems.stern_plane_actuator.rate_limit, 5 * degree, 1e-15);
  EXPECT_EQ(o.subsystems.speed_actuator.rate_limit, 0.1);  // m/s², not degrees
  EXPECT_NEAR(o.subsystems.stern_planes.value_at(20), -1 * degree, 1e-15);
  EXPECT_EQ(o.subsystems.commanded_speed.value_at(-1), 3);
  EXPECT_EQ(o.subsystems.commanded_speed.value_at(0), 6);
  // J_bs from the resistance it balances: thrust = resistance at 6 m/s.
  const Propeller propeller(*o.subsystems.propeller);
  Vec6 ahead = Vec6::Zero();
  ahead(0) = 6;
  EXPECT_NEAR(propeller.load(ahead, 6)(0), 250421.85, 1e-3);
  EXPECT_EQ(o.integrator.max_correctors, 10);
}

TEST(ManoeuvreCase, ReadsAutopilotOrdersAndTheZigZag) {
  const ManoeuvreCase turn = read("turning-circle.yaml");
  ASSERT_TRUE(turn.options.subsystems.autopilot);
  ASSERT_EQ(turn.options.subsystems.autopilot_orders.size(), 1u);
  EXPECT_EQ(turn.options.subsystems.autopilot_orders[0].kind, AutopilotOrder::Kind::depth);
  EXPECT_EQ(turn.options.subsystems.autopilot_orders[0].value, 100);
  EXPECT_NEAR(turn.options.subsystems.autopilot->depth.proportional, 0.5 * degree,
              1e-15);                                                         // deg/m in the file
  EXPECT_TRUE(std::isinf(turn.options.subsystems.ballast->blow_start_time));  // not blown
  const ManoeuvreCase zz = read("zig-zag-vertical.yaml");
  ASSERT_TRUE(zz.options.subsystems.zig_zag);
  EXPECT_EQ(zz.options.subsystems.zig_zag_plane, ZigZagPlane::vertical);
  EXPECT_NEAR(zz.options.subsystems.zig_zag->switch_angle, 10 * degree, 1e-15);
}

TEST(ManoeuvreCase, BadInputNamesItsPlace) {
  EXPECT_NE(input_error("rising-s1.yaml", {"submarine.coefficients.values.K_vv=1"})
                .find("unknown key 'K_vv'"),
            std::string::npos);
  EXPECT_NE(input_error("rising-s1.yaml", {"submarine.propeller.self_propulsion_advance_ratio=1"})
                .find("give one of self_propulsion_advance_ratio"),
            std::string::npos);
  EXPECT_NE(input_error("rising-s1.yaml", {"autopilot={orders: [{time: 1, depth: 5, pitch: 2}]}"})
                .find("an order keeps one of"),
            std::string::npos);
  EXPECT_NE(
      input_error("rising-s1.yaml", {"flow={kinematic_viscosity: 1e-6}"}).find("solves no flow"),
      std::string::npos);
  EXPECT_NE(input_error("rising-s1.yaml", {"manoeuvre.type=zig-zag"}).find("needs the zig_zag"),
            std::string::npos);
  EXPECT_NE(input_error("rising-s1.yaml", {"commands.stern_planes=[{time: 5, value: 1}, "
                                           "{time: 2, value: 0}]"})
                .find("commands.stern_planes"),
            std::string::npos);
}

}  // namespace
}  // namespace oversea
