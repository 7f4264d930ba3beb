#include "grids/BodyOfRevolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

BodyOfRevolutionOptions small_options() {
  BodyOfRevolutionOptions o;
  o.n_axial = 8;
  o.n_around = 6;
  o.n_radial = 3;
  o.first_cell_height = 0.05;
  o.outer_distance = 0.5;
  return o;
}

TEST(BodyOfRevolution, CountsFollowTheFormula) {
  const RadiusProfile profile = RadiusProfile::spheroid(1.0, 0.4);
  const BodyOfRevolutionOptions o = small_options();
  const GeneratedGrid g = make_body_of_revolution(profile, o, "hull");
  const MeshTopology& t = g.topology;
  const Index n = o.n_axial, k = o.n_around, m = o.n_radial;
  EXPECT_EQ(t.n_points(), (2 + (n - 1) * k) * (m + 1));
  EXPECT_EQ(t.n_cells(), n * k * m);
  Index prisms = 0;
  for (CellShape s : t.cell_shapes)
    prisms += s == CellShape::prism;
  EXPECT_EQ(prisms, 2 * k * m);
  // Faces between layers, between stations, between azimuthal neighbours.
  EXPECT_EQ(t.n_internal_faces(), (m - 1) * n * k + (n - 1) * m * k + n * m * k);
  ASSERT_EQ(t.patches.size(), 2u);
  EXPECT_EQ(t.patches[0].name, "wall");
  EXPECT_EQ(t.patches[1].name, "outer");
  EXPECT_EQ(t.patches[0].n_faces, n * k);
  EXPECT_EQ(t.patches[1].n_faces, n * k);
  const MeshGeometry geo = test::expect_valid_cells(t);

  ASSERT_TRUE(g.body_surface.has_value());
  const SurfaceMesh& body = *g.body_surface;
  test::expect_closed_outward(body);
  EXPECT_EQ(body.triangles.size(), static_cast<std::size_t>(2 * k + 2 * (n - 2) * k));
  // The wall faces are planar (isosceles trapezoids and pole triangles), so
  // the volume they enclose is the body surface's, to round-off; they face
  // into the body (out of the domain).
  const Patch& wall = t.patches[0];
  Real enclosed = 0;
  for (Index f = wall.first_face; f < wall.first_face + wall.n_faces; ++f) {
    enclosed -= geo.face_area[f].dot(geo.face_centre[f]) / 3.0;
  }
  EXPECT_NEAR(enclosed, body.enclosed_volume(), 1e-12 * body.enclosed_volume());
  // The wall points lie on the profile.
  for (const Vec3& x : body.points) {
    EXPECT_NEAR(std::hypot(x.y(), x.z()), profile.radius(x.x()), 1e-12);
  }
}

TEST(BodyOfRevolution, LayersAndEndClustering) {
  const RadiusProfile profile = RadiusProfile::spheroid(2.0, 0.3);
  BodyOfRevolutionOptions o;
  o.n_axial = 24;
  o.n_around = 8;
  o.end_spacing = 0.02;
  o.first_cell_height = 0.002;
  o.growth_ratio = 1.3;
  o.outer_distance = 1.0;
  const GeneratedGrid g = make_body_of_revolution(profile, o, "hull");
  test::expect_valid_cells(g.topology);
  const auto& pts = g.topology.points;
  // Nose pole at index 0 of each layer; its first layer sits first_cell_height
  // ahead of the nose along the axis.
  const Index per_layer = 2 + (o.n_axial - 1) * o.n_around;
  EXPECT_NEAR(pts[0].x(), -2.0, 1e-15);
  EXPECT_NEAR(pts[per_layer].x(), -2.0 - 0.002, 1e-15);
  EXPECT_EQ(pts[per_layer].y(), 0.0);
  EXPECT_EQ(pts[per_layer].z(), 0.0);
  // Station 1 (first point of its ring, at θ = 0) lies end_spacing along the
  // meridian from the nose.
  const Eigen::Vector2d station = profile.point(0.02);
  EXPECT_NEAR((pts[1] - Vec3(station.x(), station.y(), 0.0)).norm(), 0.0, 1e-12);
  bool smoothed = false;
  for (const auto& note : g.notes)
    smoothed = smoothed || note.find("smoothed") != std::string::npos;
  EXPECT_TRUE(smoothed);
}

// Exact volume between a convex body and its parallel surface at distance D
// (Steiner): A·D + M·D² + 4/3·π·D³, M the integral of mean curvature. For the
// spheroid x = −a cos φ, r = b sin φ (meridian curvature ab/w³, parallel
// curvature a/(bw), dA = 2π b sin φ w dφ, w² = a² sin² φ + b² cos² φ),
// M = π a (2 + b² I) with I = ∫₀^π sin φ / w² dφ = ∫₋₁¹ du / (a² − (a² − b²) u²).
Real parallel_shell_volume(Real a, Real b, Real area, Real distance) {
  Real integral = 2 / (a * a);  // sphere
  if (a > b) {
    const Real c = std::sqrt(a * a - b * b);
    integral = 2 / (a * c) * std::atanh(c / a);
  } else if (a < b) {
    const Real c = std::sqrt(b * b - a * a);
    integral = 2 / (a * c) * std::atan(c / a);
  }
  const Real m = pi * a * (2 + b * b * integral);
  return area * distance + m * distance * distance + 4.0 / 3.0 * pi * std::pow(distance, 3);
}

// The geometry convergence for the body of revolution: enclosed body
// volume against 4/3·π·a·b², and (with straight normal offsets, so the outer
// boundary is the exact parallel surface) the mesh volume against the exact
// shell, on three grids refined by 2 in every direction.
TEST(BodyOfRevolution, SpheroidVolumesConvergeAtSecondOrder) {
  const Real a = 1.0, b = 0.5, distance = 0.5;
  const RadiusProfile profile = RadiusProfile::spheroid(a, b);
  const Real body_exact = profile.exact_volume();
  const Real shell_exact = parallel_shell_volume(a, b, profile.exact_area(), distance);
  // Self-check of the Steiner formula on a sphere: 4/3·π((R+D)³ − R³).
  EXPECT_NEAR(parallel_shell_volume(1.0, 1.0, 4 * pi, 0.5), 4.0 / 3.0 * pi * (1.5 * 1.5 * 1.5 - 1),
              1e-13);
  Real e_body[3], e_mesh[3], e_area[3];
  for (int level = 0; level < 3; ++level) {
    BodyOfRevolutionOptions o;
    o.n_axial = 16 << level;
    o.n_around = 8 << level;
    o.n_radial = 2 << level;
    o.first_cell_height = 0.1 / (1 << level);
    o.outer_distance = distance;
    o.normal_smoothing = 0;
    const GeneratedGrid g = make_body_of_revolution(profile, o, "spheroid");
    const MeshGeometry geo = test::expect_valid_cells(g.topology);
    test::expect_closed_outward(*g.body_surface);
    e_body[level] = std::abs(g.body_surface->enclosed_volume() - body_exact) / body_exact;
    e_area[level] = std::abs(g.body_surface->area() - profile.exact_area()) / profile.exact_area();
    e_mesh[level] = std::abs(test::total_volume(geo) - shell_exact) / shell_exact;
  }
  const Real pb1 = test::observed_order(e_body[0], e_body[1]);
  const Real pb2 = test::observed_order(e_body[1], e_body[2]);
  const Real pa1 = test::observed_order(e_area[0], e_area[1]);
  const Real pa2 = test::observed_order(e_area[1], e_area[2]);
  const Real pm1 = test::observed_order(e_mesh[0], e_mesh[1]);
  const Real pm2 = test::observed_order(e_mesh[1], e_mesh[2]);
  std::printf("spheroid body volume: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", e_body[0],
              e_body[1], e_body[2], pb1, pb2);
  std::printf("spheroid body area:   errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", e_area[0],
              e_area[1], e_area[2], pa1, pa2);
  std::printf("spheroid shell volume: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n",
              e_mesh[0], e_mesh[1], e_mesh[2], pm1, pm2);
  EXPECT_GE(pb2, 1.8);
  EXPECT_GE(pa2, 1.8);
  EXPECT_GE(pm2, 1.8);
}

// A hull with a waist: the meridian is concave around x = 2 with a radius of
// curvature far below the outer distance.
RadiusProfile waisted_hull() {
  std::vector<Real> x, r;
  const int n = 200;
  for (int q = 0; q <= n; ++q) {
    const Real u = static_cast<Real>(q) / n;
    // Cosine spacing packs samples at the blunt ends.
    const Real xi = 0.5 * (1 - std::cos(pi * u));
    x.push_back(4.0 * xi);
    const Real waist = 1 - 0.5 * std::exp(-std::pow((4.0 * xi - 2.0) / 0.35, 2));
    r.push_back(q == 0 || q == n ? 0.0 : 0.6 * std::sqrt(std::sin(pi * xi)) * waist);
  }
  return RadiusProfile::table(x, r);
}

TEST(BodyOfRevolution, SmoothingKeepsConcaveOffsetsFromCrossing) {
  const RadiusProfile profile = waisted_hull();
  BodyOfRevolutionOptions o;
  o.n_axial = 48;
  o.n_around = 8;
  o.first_cell_height = 0.005;
  o.growth_ratio = 1.25;
  o.outer_distance = 1.5;
  o.normal_smoothing = 0;
  test::expect_input_error([&] { make_body_of_revolution(profile, o, "waist"); },
                           {"grid 'waist'", "offset layers cross", "normal_smoothing"});
  o.normal_smoothing = 1.0;
  // The smoothing width is set in metres, not stations: a finer meridian stays valid.
  for (Index n_axial : {48, 96}) {
    o.n_axial = n_axial;
    const GeneratedGrid g = make_body_of_revolution(profile, o, "waist");
    test::expect_valid_cells(g.topology);
    test::expect_closed_outward(*g.body_surface);
    // Eight azimuthal cells inscribe an octagon: area factor 8/(2π)·sin(2π/8).
    const Real octagon = 8 / (2 * pi) * std::sin(2 * pi / 8);
    EXPECT_NEAR(g.body_surface->enclosed_volume(), octagon * profile.exact_volume(),
                0.01 * profile.exact_volume());
  }
}

TEST(BodyOfRevolution, HalfSectorsEndOnTheirSymmetryPlane) {
  const RadiusProfile profile = RadiusProfile::spheroid(1.0, 0.4);
  BodyOfRevolutionOptions whole_options = small_options();
  whole_options.n_around *= 2;  // the halves' angular spacing
  const GeneratedGrid whole = make_body_of_revolution(profile, whole_options, "hull");
  for (RevolutionSector sector : {RevolutionSector::y_positive, RevolutionSector::y_negative,
                                  RevolutionSector::z_positive, RevolutionSector::z_negative}) {
    BodyOfRevolutionOptions o = small_options();
    o.sector = sector;
    const GeneratedGrid g = make_body_of_revolution(profile, o, "hull");
    const MeshTopology& t = g.topology;
    const Index n = o.n_axial, k = o.n_around, m = o.n_radial;
    EXPECT_EQ(t.n_cells(), n * k * m);
    EXPECT_EQ(t.n_points(), (2 + (n - 1) * (k + 1)) * (m + 1));
    EXPECT_EQ(test::patch_size(t, "symmetry"), 2 * n * m) << to_string(sector);
    const MeshGeometry geo = test::expect_valid_cells(t);
    // The half lies on its side of the plane, and its cut faces on the plane.
    const bool across_y =
        sector == RevolutionSector::y_positive || sector == RevolutionSector::y_negative;
    const Real side =
        sector == RevolutionSector::y_positive || sector == RevolutionSector::z_positive ? 1.0
                                                                                         : -1.0;
    const int axis = across_y ? 1 : 2;
    for (Index c = 0; c < t.n_cells(); ++c)
      EXPECT_GT(side * geo.cell_centre[c][axis], 0.0) << to_string(sector);
    const Patch& cut = t.patches[static_cast<std::size_t>(t.find_patch("symmetry"))];
    for (Index f = cut.first_face; f < cut.first_face + cut.n_faces; ++f)
      EXPECT_NEAR(geo.face_centre[f][axis], 0.0, 1e-12) << to_string(sector);
    // Half the whole grid's volume; the body surface is the whole body.
    EXPECT_NEAR(test::total_volume(geo), 0.5 * test::total_volume(compute_geometry(whole.topology)),
                1e-12);
    test::expect_closed_outward(*g.body_surface);
    EXPECT_NEAR(g.body_surface->enclosed_volume(), whole.body_surface->enclosed_volume(), 1e-12);
  }
}

TEST(BodyOfRevolution, BadOptionsAreInputErrors) {
  using test::expect_input_error;
  const RadiusProfile profile = RadiusProfile::spheroid(1.0, 0.4);
  auto with = [&](auto change) {
    return [&profile, change] {
      BodyOfRevolutionOptions o = small_options();
      change(o);
      make_body_of_revolution(profile, o, "hull");
    };
  };
  expect_input_error(with([](auto& o) { o.n_axial = 1; }), {"grid 'hull'", "n_axial (1)"});
  expect_input_error(with([](auto& o) { o.n_around = 2; }), {"n_around"});
  expect_input_error(with([](auto& o) { o.outer_distance = 0; }), {"outer_distance"});
  expect_input_error(with([](auto& o) { o.end_spacing = 1.0; }), {"end_spacing"});
  expect_input_error(with([](auto& o) { o.first_cell_height = 2.0; }), {"first_cell_height"});
  expect_input_error(with([](auto& o) { o.normal_smoothing = -1; }), {"normal_smoothing"});
  expect_input_error(with([](auto& o) { o.n_radial = -1; }), {"n_radial"});
  expect_input_error(with([](auto& o) {
                       o.n_radial = 0;
                       o.growth_ratio = 0.5;
                     }),
                     {"growth_ratio"});
}

}  // namespace
}  // namespace oversea
