// First-cell heights for a target y+ (grids/WallSpacing.hpp): Schlichting's
// flat-plate friction, the centre at the target, the range it holds in, and
// the case keys of the body generators.
#include "grids/WallSpacing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

TEST(WallSpacing, CentreOfTheFirstCellIsAtTheTargetYPlus) {
  // Re_x = 1e7: C_f = (2·7 − 0.65)^−2.3 = 0.0025787.
  WallYPlusTarget t;
  t.y_plus = 30;
  t.speed = 10;
  t.kinematic_viscosity = 1e-6;
  t.length = 1;
  const WallSpacing w = wall_spacing_for_y_plus(t, "");
  EXPECT_NEAR(w.reynolds, 1e7, 1e-6);
  EXPECT_NEAR(w.skin_friction, std::pow(13.35, -2.3), 1e-15);
  EXPECT_NEAR(w.skin_friction, 0.0025787, 1e-7);
  EXPECT_NEAR(w.friction_velocity, 10 * std::sqrt(0.5 * w.skin_friction), 1e-15);
  EXPECT_NEAR(0.5 * w.first_cell_height * w.friction_velocity / 1e-6, 30.0, 1e-9);
  // The study's submarine at 3 m/s, nu 8.7e-7 (1025 kg/m^3, 8.899e-4 Pa s),
  // y+ 50 at half its length: Re 1.2e8, C_f 0.00183, u_tau 0.091 m/s, and a
  // first cell under a millimetre high (the centre at 0.48 mm).
  t = {50, 3.0, 8.899e-4 / 1025, 35.0};
  const WallSpacing sub = wall_spacing_for_y_plus(t, "");
  EXPECT_NEAR(sub.reynolds, 1.2094e8, 1e4);
  EXPECT_NEAR(sub.skin_friction, 0.00183, 1e-5);
  EXPECT_NEAR(sub.first_cell_height, 9.6e-4, 0.2e-4);
  EXPECT_NE(sub.describe(t).find("y+ 50"), std::string::npos);
}

TEST(WallSpacing, OutsideTheFormulasRangeIsAnError) {
  WallYPlusTarget t{30, 0.01, 1e-6, 1};  // Re 1e4: laminar
  test::expect_input_error([&] { wall_spacing_for_y_plus(t, "grid 'hull': "); },
                           {"grid 'hull'", "Re_x", "first_cell_height instead"});
  t = {30, 10, -1e-6, 1};
  test::expect_input_error([&] { wall_spacing_for_y_plus(t, ""); }, {"kinematic_viscosity"});
}

TEST(WallSpacing, BodyGridsTakeItFromTheCase) {
  const CaseDocument doc = CaseDocument::parse(R"(generator:
  type: body-of-revolution
  profile: {type: spheroid, semi_axis_x: 35.0, semi_axis_r: 4.0}
  n_axial: 16
  n_around: 8
  outer_distance: 4.0
  wall_y_plus: {target: 50, speed: 3.0, kinematic_viscosity: 8.68e-7, length: 35.0}
)",
                                               "hull.yaml", {});
  const GeneratedGrid g = generate_grid(doc.root().section("generator"), "hull");
  ASSERT_FALSE(g.notes.empty());
  EXPECT_NE(g.notes.front().find("first cell"), std::string::npos);
  EXPECT_NE(g.notes.front().find("y+ 50"), std::string::npos);
  const WallSpacing w = wall_spacing_for_y_plus({50, 3.0, 8.68e-7, 35.0}, "");
  // The first layer off the nose pole, along the axis.
  const MeshTopology& t = g.topology;
  const Index per_layer = 2 + (16 - 1) * 8;
  EXPECT_NEAR((t.points[per_layer] - t.points[0]).norm(), w.first_cell_height, 1e-12);
  const CaseDocument both = CaseDocument::parse(R"(generator:
  type: body-of-revolution
  profile: {type: spheroid, semi_axis_x: 35.0, semi_axis_r: 4.0}
  n_axial: 16
  n_around: 8
  outer_distance: 4.0
  first_cell_height: 0.01
  wall_y_plus: {target: 50, speed: 3.0, kinematic_viscosity: 8.68e-7, length: 35.0}
)",
                                                "hull.yaml", {});
  test::expect_input_error([&] { generate_grid(both.root().section("generator"), "hull"); },
                           {"hull.yaml:8", "either first_cell_height or wall_y_plus"});
}

}  // namespace
}  // namespace oversea
