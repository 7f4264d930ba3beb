// The parametric STR-like submarine meridian (grids/SubmarineMeridian.hpp):
// proportions, the nose and tail formulas, the tangent tail cap, and volume and
// area against closed forms for the elliptic nose and parabolic tail.
#include "grids/SubmarineMeridian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(SubmarineMeridian, DefaultsHaveTheStudysProportions) {
  const SubmarineMeridianOptions o;  // L = 70 m, L/D = 8.75 (PHYSICS.md)
  const RadiusProfile hull = submarine_meridian(o);
  EXPECT_EQ(hull.x_nose(), 0.0);
  EXPECT_EQ(hull.x_tail(), 70.0);
  EXPECT_EQ(hull.radius(35.0), 4.0);  // D = 8 m on the midbody
  Real r_max = 0;
  for (int q = 0; q <= 70000; ++q)
    r_max = std::max(r_max, hull.radius(70.0 * q / 70000));
  EXPECT_EQ(r_max, 4.0);
  // The nose ends and the tail starts where the options say: full radius up to
  // there, below it just outside.
  EXPECT_EQ(hull.radius(0.15 * 70), 4.0);
  EXPECT_EQ(hull.radius(70 - 0.25 * 70), 4.0);
  EXPECT_LT(hull.radius(0.15 * 70 - 0.1), 4.0);
  EXPECT_LT(hull.radius(70 - 0.25 * 70 + 0.1), 4.0);
  // ≈ 3000 t of sea water, the study's displacement.
  EXPECT_NEAR(1025 * hull.exact_volume() / 1000, 3000, 100);
}

TEST(SubmarineMeridian, NoseIsMyringsForm) {
  for (Real n : {2.0, 3.0, 1.5}) {
    SubmarineMeridianOptions o;
    o.nose_exponent = n;
    const RadiusProfile hull = submarine_meridian(o);
    const Real nose = 0.15 * 70, r_max = 4.0;
    for (Real x : {0.2, 1.0, 3.0, 6.0, 10.0}) {
      const Real xi = 1 - x / nose;
      const Real expected = r_max * std::pow(1 - xi * xi, 1 / n);
      // Linear interpolation between samples; they lie on the curve.
      EXPECT_NEAR(hull.radius(x), expected, 2e-5 * r_max) << "n = " << n << ", x = " << x;
    }
  }
}

TEST(SubmarineMeridian, TailCapIsTangentAndClosesAtTheLength) {
  for (Real m : {2.0, 4.0}) {
    SubmarineMeridianOptions o;
    o.tail_exponent = m;
    o.tail_cap_fraction = 0.2;
    const SubmarineTailCap cap = submarine_tail_cap(o);
    const Real r_max = 4.0, tail_start = 70 - 0.25 * 70;
    EXPECT_NEAR(cap.centre_x + cap.sphere_radius, 70.0, 1e-12 * 70);
    EXPECT_NEAR(cap.joint_radius, 0.2 * r_max, 1e-14);
    // The joint is on the tail curve and on the sphere ...
    const Real eta = (cap.joint_x - tail_start) / cap.cone_length;
    EXPECT_NEAR(r_max * (1 - std::pow(eta, m)), cap.joint_radius, 1e-12);
    EXPECT_NEAR(std::hypot(cap.joint_x - cap.centre_x, cap.joint_radius), cap.sphere_radius, 1e-12);
    // ... and the two have the same slope there.
    const Real tail_slope = -r_max * m * std::pow(eta, m - 1) / cap.cone_length;
    const Real sphere_slope = -(cap.joint_x - cap.centre_x) / cap.joint_radius;
    EXPECT_NEAR(tail_slope, sphere_slope, 1e-12);
    // The meridian is the sphere beyond the joint.
    const RadiusProfile hull = submarine_meridian(o);
    for (Real f : {0.1, 0.5, 0.9}) {  // (the last interval is √-shaped)
      const Real x = cap.joint_x + f * (70 - cap.joint_x);
      const Real dx = x - cap.centre_x;
      EXPECT_NEAR(hull.radius(x), std::sqrt(cap.sphere_radius * cap.sphere_radius - dx * dx),
                  2e-5 * cap.sphere_radius)
          << "m = " << m << ", x = " << x;
    }
  }
}

TEST(SubmarineMeridian, NoKinksAnywhere) {
  // Consecutive normals along the meridian turn by little: the nose, midbody,
  // tail and cap join tangentially (a cap meeting the tail at the wrong slope,
  // or a tail meeting the midbody at an angle, would turn by degrees at once).
  const RadiusProfile hull = submarine_meridian({});
  const int n = 40000;
  Real worst = 0;
  for (int q = 0; q < n; ++q) {
    const Eigen::Vector2d a = hull.normal(hull.arc_length() * q / n);
    const Eigen::Vector2d b = hull.normal(hull.arc_length() * (q + 1) / n);
    worst = std::max(worst, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
  }
  EXPECT_LT(worst * 180 / pi, 1.5);
}

// Volume and area of the elliptic-nose (n = 2), parabolic-tail (m = 2) hull in
// closed form: half a prolate spheroid, a cylinder, the revolved parabola up to
// the joint, and a spherical segment.
struct Closed {
  Real volume, area;
};
Closed closed_form(const SubmarineMeridianOptions& o) {
  const SubmarineTailCap cap = submarine_tail_cap(o);
  const Real r = 0.5 * o.length / o.length_to_diameter;
  const Real nose = o.nose_fraction * o.length, tail = o.tail_fraction * o.length;
  const Real mid = o.length - nose - tail, lambda = cap.cone_length;
  const Real eta_j = (cap.joint_x - (o.length - tail)) / lambda;
  const Real h = o.length - cap.joint_x;  // height of the spherical segment
  Closed c;
  c.volume = 2.0 / 3.0 * pi * r * r * nose + pi * r * r * mid +
             pi * r * r * lambda * (eta_j - 2 * std::pow(eta_j, 3) / 3 + std::pow(eta_j, 5) / 5) +
             pi * h * h * (3 * cap.sphere_radius - h) / 3;
  const Real e = std::sqrt(1 - r * r / (nose * nose));  // needs nose > r
  Real tail_area = 0;
  const int q = 2000;  // Simpson on the smooth parabola
  for (int k = 0; k <= q; ++k) {
    const Real eta = eta_j * k / q;
    const Real f = r * (1 - eta * eta) * std::hypot(1.0, 2 * r * eta / lambda);
    tail_area += (k == 0 || k == q ? 1 : (k % 2 ? 4 : 2)) * f;
  }
  tail_area *= 2 * pi * lambda * eta_j / (3 * q);
  c.area = pi * r * r + pi * r * nose * std::asin(e) / e + 2 * pi * r * mid + tail_area +
           2 * pi * cap.sphere_radius * h;
  return c;
}

TEST(SubmarineMeridian, VolumeAndAreaConvergeToTheClosedForm) {
  SubmarineMeridianOptions no_midbody;
  no_midbody.nose_fraction = 0.4, no_midbody.tail_fraction = 0.6;
  for (const SubmarineMeridianOptions& base : {SubmarineMeridianOptions{}, no_midbody}) {
    Real volume[3], area[3];
    for (int k = 0; k < 3; ++k) {
      SubmarineMeridianOptions o = base;
      o.samples_per_segment = 64 << k;
      const RadiusProfile hull = submarine_meridian(o);
      volume[k] = hull.exact_volume();
      area[k] = hull.exact_area();
    }
    const Real v = test::expect_second_order(volume, "volume");  // measured 2.000
    const Real a = test::expect_second_order(area, "area");
    const Closed exact = closed_form(base);
    EXPECT_NEAR(v, exact.volume, 1e-7 * exact.volume);
    EXPECT_NEAR(a, exact.area, 1e-7 * exact.area);
    // Inside the circumscribed cylinder (the hull is convex).
    const Real r = 0.5 * base.length / base.length_to_diameter;
    EXPECT_GT(volume[2], 0.0);
    EXPECT_LT(volume[2], pi * r * r * base.length);
    EXPECT_GT(area[2], 0.0);
    EXPECT_LT(area[2], 2 * pi * r * base.length + 2 * pi * r * r);
  }
}

TEST(SubmarineMeridian, BadInputIsInputErrorNamingTheKey) {
  using test::expect_input_error;
  auto with = [](auto change) {
    return [change] {
      SubmarineMeridianOptions o;
      change(o);
      submarine_meridian(o);
    };
  };
  expect_input_error(with([](auto& o) { o.length = -70; }), {"length (-70 m)", "positive"});
  expect_input_error(with([](auto& o) { o.length_to_diameter = 0; }),
                     {"length_to_diameter (0)", "positive"});
  expect_input_error(with([](auto& o) { o.nose_fraction = 0; }), {"nose_fraction (0)"});
  expect_input_error(with([](auto& o) { o.tail_fraction = -0.1; }), {"tail_fraction (-0.1)"});
  expect_input_error(with([](auto& o) { o.nose_fraction = 0.6, o.tail_fraction = 0.5; }),
                     {"nose_fraction + tail_fraction", "1.1", "at most 1"});
  expect_input_error(with([](auto& o) { o.nose_exponent = 1.0; }),
                     {"nose_exponent (1)", "[1.5, 6]"});
  expect_input_error(with([](auto& o) { o.tail_exponent = 7.0; }),
                     {"tail_exponent (7)", "[1.5, 6]"});
  expect_input_error(with([](auto& o) { o.tail_cap_fraction = 0.0; }),
                     {"tail_cap_fraction (0)", "(0, 0.5]"});
  expect_input_error(with([](auto& o) { o.tail_cap_fraction = 0.6; }),
                     {"tail_cap_fraction (0.6)", "(0, 0.5]"});
  expect_input_error(with([](auto& o) { o.samples_per_segment = 2; }),
                     {"samples_per_segment (2)", "at least 4"});
  expect_input_error([] { submarine_tail_cap({.length = NAN}); }, {"length (nan"});
}

TEST(SubmarineMeridian, ReadFromTheCaseFile) {
  const std::string yaml =
      "type: body-of-revolution\n"
      "profile: {type: submarine, length: 70, length_to_diameter: 8.75, nose_fraction: 0.15,\n"
      "          tail_fraction: 0.25, tail_exponent: 2.5, samples_per_segment: 64}\n"
      "n_axial: 40\nn_around: 8\nn_radial: 4\n"
      "outer_distance: 3\nfirst_cell_height: 0.05\n";
  const GeneratedGrid g = generate_grid(CaseDocument::parse(yaml, "case.yaml", {}).root(), "hull");
  test::expect_valid_cells(g.topology);
  ASSERT_TRUE(g.body_surface.has_value());
  SubmarineMeridianOptions o;
  o.tail_exponent = 2.5;
  // Inscribed in the hull: 8 sides keep sin(2π/8)·8/(2π) = 0.9003 of each
  // section's area, and 40 stations lose a little more.
  const Real polygon = submarine_meridian(o).exact_volume() * 8 / (2 * pi) * std::sin(2 * pi / 8);
  EXPECT_LT(g.body_surface->enclosed_volume(), polygon);
  EXPECT_GT(g.body_surface->enclosed_volume(), 0.98 * polygon);
  ASSERT_FALSE(g.notes.empty());
  EXPECT_NE(g.notes.front().find("submarine"), std::string::npos) << g.notes.front();
  auto read = [](const std::string& profile) {
    return [profile] {
      generate_grid(CaseDocument::parse("type: body-of-revolution\nprofile: " + profile +
                                            "\nn_axial: 40\nn_around: 8\n"
                                            "outer_distance: 3\nfirst_cell_height: 0.05\n",
                                        "case.yaml", {})
                        .root(),
                    "hull");
    };
  };
  test::expect_input_error(read("{type: submarine, nose_fracton: 0.2}"),
                           {"case.yaml:2", "nose_fracton", "nose_fraction"});
  test::expect_input_error(read("{type: submarine, nose_exponent: 9}"),
                           {"case.yaml:2", "nose_exponent", "<= 6"});
  // Relations between keys are checked by the builder, reported at the section.
  test::expect_input_error(read("{type: submarine, nose_fraction: 0.5, tail_fraction: 0.6}"),
                           {"case.yaml:2", "profile", "nose_fraction + tail_fraction"});
}

}  // namespace
}  // namespace oversea
