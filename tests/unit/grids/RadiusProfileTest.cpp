#include "grids/RadiusProfile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(RadiusProfile, SphereIsParameterisedByArcLength) {
  const RadiusProfile sphere = RadiusProfile::spheroid(1.0, 1.0);
  EXPECT_NEAR(sphere.arc_length(), pi, 1e-13);
  EXPECT_EQ(sphere.x_nose(), -1.0);
  EXPECT_EQ(sphere.x_tail(), 1.0);
  for (Real s : {0.0, 0.1, 1.0, 2.0, 3.0, pi}) {
    const Eigen::Vector2d p = sphere.point(s), n = sphere.normal(s);
    EXPECT_NEAR(p.x(), -std::cos(s), 1e-13);
    EXPECT_NEAR(p.y(), std::sin(s), 1e-13);
    EXPECT_NEAR(n.x(), -std::cos(s), 1e-13);
    EXPECT_NEAR(n.y(), std::sin(s), 1e-13);
  }
  EXPECT_NEAR(sphere.exact_volume(), 4.0 / 3.0 * pi, 1e-14);
  EXPECT_NEAR(sphere.exact_area(), 4.0 * pi, 1e-13);
  EXPECT_NEAR(sphere.radius(0.6), 0.8, 1e-15);
}

// Area by quadrature of 2π ∫ r ds along the profile's own arc length.
Real area_by_quadrature(const RadiusProfile& p) {
  const int n = 4000;
  const Real h = p.arc_length() / n;
  Real sum = 0;
  for (int q = 0; q < n; ++q)
    sum += p.point((q + 0.5) * h).y();
  return 2 * pi * sum * h;
}

TEST(RadiusProfile, SpheroidPointsNormalsAndArcLength) {
  for (const auto& [a, b] : {std::pair{2.0, 0.5}, std::pair{0.6, 1.5}}) {
    const RadiusProfile p = RadiusProfile::spheroid(a, b, 3.0);
    const Real length = p.arc_length();
    for (int q = 1; q < 50; ++q) {
      const Real s = length * q / 50;
      const Eigen::Vector2d x = p.point(s);
      const Real u = (x.x() - 3.0) / a, v = x.y() / b;
      EXPECT_NEAR(u * u + v * v, 1.0, 1e-13);
      // Unit speed and normal ⟂ tangent (central differences).
      const Real ds = 1e-5;
      const Eigen::Vector2d t = (p.point(s + ds) - p.point(s - ds)) / (2 * ds);
      EXPECT_NEAR(t.norm(), 1.0, 1e-8);
      EXPECT_NEAR(t.dot(p.normal(s)), 0.0, 1e-8);
      EXPECT_NEAR(p.normal(s).x() * t.y() - p.normal(s).y() * t.x(), -1.0, 1e-8);
    }
    EXPECT_NEAR(p.exact_volume(), 4.0 / 3.0 * pi * a * b * b, 1e-14);
    EXPECT_NEAR(p.exact_area(), area_by_quadrature(p), 1e-6 * p.exact_area());
    EXPECT_EQ(p.normal(0.0), Eigen::Vector2d(-1.0, 0.0));
    EXPECT_EQ(p.normal(length), Eigen::Vector2d(1.0, 0.0));
  }
}

TEST(RadiusProfile, TableIsThePolyline) {
  const RadiusProfile p = RadiusProfile::table({0.0, 1.0, 3.0}, {0.0, 1.0, 0.0});
  EXPECT_NEAR(p.arc_length(), std::sqrt(2.0) + std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(p.exact_volume(), pi / 3.0 + 2.0 * pi / 3.0, 1e-14);
  EXPECT_NEAR(p.exact_area(), pi * std::sqrt(2.0) + pi * std::sqrt(5.0), 1e-14);
  EXPECT_NEAR(p.radius(2.0), 0.5, 1e-15);
  EXPECT_NEAR(p.point(0.5 * std::sqrt(2.0)).x(), 0.5, 1e-15);
  // On a segment its normal, at a sample the bisector.
  const Eigen::Vector2d first = Eigen::Vector2d(-1.0, 1.0).normalized();
  const Eigen::Vector2d second = Eigen::Vector2d(1.0, 2.0).normalized();
  EXPECT_NEAR((p.normal(0.3) - first).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.normal(std::sqrt(2.0)) - (first + second).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.normal(2.0) - second).norm(), 0.0, 1e-15);
}

TEST(RadiusProfile, BadInputIsInputError) {
  using test::expect_input_error;
  expect_input_error([] { RadiusProfile::spheroid(0.0, 1.0); }, {"spheroid", "a (0)"});
  expect_input_error([] { RadiusProfile::table({0, 1}, {0, 0}); }, {"at least 3 samples"});
  expect_input_error([] { RadiusProfile::table({0, 1, 2}, {0, 1}); }, {"samples"});
  expect_input_error(
      [] {
        RadiusProfile::table({0, 1, 1, 2}, {0, 1, 1, 0});
      },
      {"x must increase strictly", "x[2]"});
  expect_input_error([] { RadiusProfile::table({0, 1, 2}, {0.1, 1, 0}); }, {"nose", "r[0]"});
  expect_input_error([] { RadiusProfile::table({0, 1, 2}, {0, 1, 0.2}); }, {"tail", "r[2]"});
  expect_input_error(
      [] {
        RadiusProfile::table({0, 1, 2, 3}, {0, 1, 0, 0});
      },
      {"positive", "r[2]"});
}

}  // namespace
}  // namespace oversea
