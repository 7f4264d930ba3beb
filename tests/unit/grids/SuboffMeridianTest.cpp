// The DARPA SUBOFF bare-hull meridian (grids/SuboffMeridian.hpp) against the
// figures of Groves, Huang & Chang (1989), DTRC/SHD-1298-01, as recorded in
// shared/reference/suboff_hull.json, and against Roddy's (1990) independent
// offset table (shared/reference/suboff_hull_offsets.csv).
#include "grids/SuboffMeridian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

constexpr Real foot = 0.3048;  // [m]

// The report's equations with its printed six-decimal constants, in feet
// (suboff_hull.json "segments"), written out again here so the test does not
// share the implementation's exact fractions or its Horner form.
Real printed_radius_ft(Real x) {
  const Real r_max = 0.8333333, rh = 0.1175, k0 = 10.0, k1 = 44.6244;
  if (x <= 0 || x >= 14.291667)
    return 0;
  if (x <= 3.333333) {
    const Real a = 0.3 * x - 1;
    const Real b = 1.126395101 * x * std::pow(a, 4) + 0.442874707 * x * x * std::pow(a, 3) + 1 -
                   std::pow(a, 4) * (1.2 * x + 1);
    return r_max * std::pow(std::max(b, 0.0), 1 / 2.1);
  }
  if (x <= 10.645833)
    return r_max;
  if (x <= 13.979167) {
    const Real xi = (13.979167 - x) / 3.333333;
    const Real b = rh * rh + rh * k0 * std::pow(xi, 2) +
                   (20 - 20 * rh * rh - 4 * rh * k0 - 0.333333 * k1) * std::pow(xi, 3) +
                   (-45 + 45 * rh * rh + 6 * rh * k0 + k1) * std::pow(xi, 4) +
                   (36 - 36 * rh * rh - 4 * rh * k0 - k1) * std::pow(xi, 5) +
                   (-10 + 10 * rh * rh + rh * k0 + 0.333333 * k1) * std::pow(xi, 6);
    return r_max * std::sqrt(b);
  }
  const Real u = 3.2 * x - 44.733333;
  return rh * r_max * std::sqrt(std::max(1 - u * u, 0.0));
}

TEST(SuboffMeridian, LengthAndMaxDiameterAreThoseOfTheModel) {
  // suboff_hull.json: overall_length_m 4.356, max_diameter_m 0.508.
  EXPECT_NEAR(suboff_length(), 4.356, 1e-4 * 4.356);
  const RadiusProfile hull = suboff_meridian();
  EXPECT_EQ(hull.x_nose(), 0.0);
  EXPECT_NEAR(hull.x_tail(), 4.356, 1e-4 * 4.356);
  EXPECT_DOUBLE_EQ(hull.x_tail(), suboff_length());
  // The largest radius anywhere on the table, and on the midbody.
  Real r_max = 0;
  for (int q = 0; q <= 20000; ++q)
    r_max = std::max(r_max, hull.radius(hull.x_tail() * q / 20000));
  EXPECT_NEAR(2 * r_max, 0.508, 1e-4 * 0.508);
  EXPECT_NEAR(2 * hull.radius(2.0), 0.508, 1e-4 * 0.508);
  // Full scale is 24 times the model: 104.5 m.
  EXPECT_NEAR(suboff_length(24.0), 24 * suboff_length(), 1e-12);
  EXPECT_NEAR(suboff_meridian(24.0).x_tail(), 104.546, 1e-3);
}

TEST(SuboffMeridian, RadiusIsThePublishedEquation) {
  // Stations in every segment, in feet: bow near the pole and near its end,
  // midbody, afterbody, cap near the aft perpendicular and near the pole.
  for (Real x_ft : {0.001, 0.07, 0.5, 1.5, 3.0, 3.3, 5.0, 10.0, 10.7, 11.5, 12.6, 13.5, 13.95, 14.0,
                    14.2, 14.28, 14.29}) {
    const Real expected = printed_radius_ft(x_ft) * foot;
    // The printed constants differ from the exact fractions by < 5e-7 ft.
    EXPECT_NEAR(suboff_radius(x_ft * foot), expected, 2e-6 * foot) << "x = " << x_ft << " ft";
    // Scaled hulls are the same shape.
    EXPECT_NEAR(suboff_radius(24 * x_ft * foot, 24.0), 24 * expected, 24 * 2e-6 * foot);
  }
  EXPECT_EQ(suboff_radius(-0.1), 0.0);
  EXPECT_EQ(suboff_radius(4.4), 0.0);
}

TEST(SuboffMeridian, RadiusMatchesRoddysOffsetTable) {
  // Roddy (1990) DTRC/SHD-1298-08 Table 2, B/Bmax at x [ft] (suboff_hull_offsets.csv).
  const std::pair<Real, Real> offsets[] = {
      {0.07, 0.29058}, {0.14, 0.39396}, {0.21, 0.46600},  {0.28, 0.52147},  {0.35, 0.56627},
      {0.42, 0.60352}, {0.49, 0.63514}, {0.70, 0.70744},  {1.40, 0.84713},  {2.10, 0.94066},
      {2.80, 0.99282}, {5.40, 1.00000}, {11.2, 0.97598},  {11.9, 0.81910},  {12.6, 0.55025},
      {13.3, 0.26835}, {14.0, 0.11724}, {14.07, 0.11243}, {14.14, 0.10074}, {14.21, 0.07920},
      {14.28, 0.03178}};
  for (const auto& [x_ft, b] : offsets) {
    // The csv records a worst difference of 2.6e-5 (at 14.28 ft, where the cap is steep).
    EXPECT_NEAR(suboff_radius(x_ft * foot) / 0.254, b, 3e-5) << "x = " << x_ft << " ft";
  }
}

TEST(SuboffMeridian, TableFollowsTheEquation) {
  const RadiusProfile hull = suboff_meridian(1.0, 256);
  // Away from the nose pole, where r ∝ x^(1/2.1) makes linear interpolation
  // first order in the maximum norm, the polyline stays within 2e-5 R_max.
  Real worst = 0;
  for (int q = 1; q < 20000; ++q) {
    const Real x = 0.05 + (hull.x_tail() - 0.05) * q / 20000;
    worst = std::max(worst, std::abs(hull.radius(x) - suboff_radius(x)));
  }
  EXPECT_LT(worst, 2e-5 * 0.254);
  EXPECT_GT(worst, 0.0);  // a polyline, not the curve
}

TEST(SuboffMeridian, VolumeAndAreaConvergeAtSecondOrder) {
  Real volume[3], area[3];
  for (int k = 0; k < 3; ++k) {
    const RadiusProfile hull = suboff_meridian(1.0, 128 << k);
    volume[k] = hull.exact_volume();
    area[k] = hull.exact_area();
  }
  // The clustered samples give 2.000; samples uniform in x on the bow would
  // give 1.85 (the r ∝ x^(1/2.1) pole).
  const Real v = test::expect_second_order(volume, "volume");
  const Real a = test::expect_second_order(area, "area");
  // Richardson's extrapolation against suboff_hull.json "derived" (quadrature
  // of the same equations, 6 decimals): 0.699211 m³ and 5.988264 m².
  EXPECT_NEAR(v, 0.699211, 1e-6);
  EXPECT_NEAR(a, 5.988264, 1e-6);
  // Volume scales with the cube, area with the square of the scale.
  const RadiusProfile full = suboff_meridian(24.0, 512);
  EXPECT_NEAR(full.exact_volume(), volume[2] * 24 * 24 * 24, 1e-12 * full.exact_volume());
  EXPECT_NEAR(full.exact_area(), area[2] * 24 * 24, 1e-12 * full.exact_area());
}

TEST(SuboffMeridian, BadInputIsInputError) {
  using test::expect_input_error;
  expect_input_error([] { suboff_meridian(0.0); }, {"scale (0)", "positive"});
  expect_input_error([] { suboff_meridian(-24.0); }, {"scale (-24)"});
  expect_input_error([] { suboff_meridian(1.0, 3); }, {"samples_per_segment (3)", "at least 4"});
  expect_input_error([] { suboff_radius(1.0, NAN); }, {"scale"});
  expect_input_error([] { suboff_length(0.0); }, {"scale"});
}

TEST(SuboffMeridian, ReadFromTheCaseFile) {
  const std::string yaml =
      "type: body-of-revolution\n"
      "profile: {type: suboff, scale: 1.0, samples_per_segment: 64}\n"
      "n_axial: 40\nn_around: 8\nn_radial: 4\n"
      "outer_distance: 0.2\nfirst_cell_height: 0.005\n";
  const GeneratedGrid g = generate_grid(CaseDocument::parse(yaml, "case.yaml", {}).root(), "hull");
  test::expect_valid_cells(g.topology);
  ASSERT_TRUE(g.body_surface.has_value());
  // Inscribed in the hull (0.6992 m³): 8 sides keep sin(2π/8)·8/(2π) = 0.9003
  // of each section's area, and 40 stations lose a little more.
  const Real polygon = 0.6992 * 8 / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / 8);
  EXPECT_LT(g.body_surface->enclosed_volume(), polygon);
  EXPECT_GT(g.body_surface->enclosed_volume(), 0.98 * polygon);
  ASSERT_FALSE(g.notes.empty());
  EXPECT_NE(g.notes.front().find("SUBOFF"), std::string::npos) << g.notes.front();
  test::expect_input_error(
      [] {
        generate_grid(CaseDocument::parse("type: body-of-revolution\n"
                                          "profile: {type: suboff, scal: 2}\n"
                                          "n_axial: 40\nn_around: 8\n"
                                          "outer_distance: 0.2\nfirst_cell_height: 0.005\n",
                                          "case.yaml", {})
                          .root(),
                      "hull");
      },
      {"case.yaml:2", "scal"});
  test::expect_input_error(
      [] {
        generate_grid(CaseDocument::parse("type: body-of-revolution\n"
                                          "profile: {type: suboff, scale: -1}\n"
                                          "n_axial: 40\nn_around: 8\n"
                                          "outer_distance: 0.2\nfirst_cell_height: 0.005\n",
                                          "case.yaml", {})
                          .root(),
                      "hull");
      },
      {"case.yaml:2", "scale", "> 0"});
}

}  // namespace
}  // namespace oversea
