#include "grids/CircleOGrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(CircleOGrid, CountsFollowTheFormula) {
  CircleOGridOptions o;
  o.n_around = 16;
  o.n_radial = 5;
  o.first_cell_height = 0.05;
  o.n_z = 3;
  const GeneratedGrid g = make_circle_o_grid(o, "cyl");
  const MeshTopology& t = g.topology;
  const Index na = 16, nr = 5, nz = 3;
  EXPECT_EQ(t.n_cells(), na * nr * nz);
  EXPECT_EQ(t.n_points(), na * (nr + 1) * (nz + 1));
  // Per z layer: faces between radial layers, faces between azimuthal
  // neighbours (periodic); then faces between z layers.
  EXPECT_EQ(t.n_internal_faces(), (na * (nr - 1) + na * nr) * nz + na * nr * (nz - 1));
  ASSERT_EQ(t.patches.size(), 4u);
  EXPECT_EQ(t.patches[0].name, "wall");
  EXPECT_EQ(t.patches[1].name, "outer");
  EXPECT_EQ(t.patches[2].name, "z_min");
  EXPECT_EQ(t.patches[3].name, "z_max");
  EXPECT_EQ(test::patch_size(t, "wall"), na * nz);
  EXPECT_EQ(test::patch_size(t, "outer"), na * nz);
  EXPECT_EQ(test::patch_size(t, "z_min"), na * nr);
  EXPECT_EQ(test::patch_size(t, "z_max"), na * nr);
  const MeshGeometry geo = test::expect_valid_cells(t);

  // The wall's area vectors point into the cylinder (out of the domain).
  const Patch& wall = t.patches[0];
  for (Index f = wall.first_face; f < wall.first_face + wall.n_faces; ++f) {
    EXPECT_LT(geo.face_area[f].dot(geo.face_centre[f]), 0.0);
  }
}

TEST(CircleOGrid, TwoDimensionalGridAndGrowthLimit) {
  CircleOGridOptions o;
  o.radius = 0.5;
  o.outer_radius = 5.0;
  o.n_around = 32;
  o.first_cell_height = 0.005;
  o.growth_ratio = 1.12;
  o.thickness = 0.1;
  const GeneratedGrid g = make_circle_o_grid(o, "cyl2d");
  const MeshTopology& t = g.topology;
  EXPECT_EQ(test::patch_size(t, "back"), t.n_cells());
  EXPECT_EQ(test::patch_size(t, "front"), t.n_cells());
  EXPECT_EQ(test::patch_size(t, "z_min"), -1);
  test::expect_valid_cells(t);
  // Radii of the first points of each ring (i = 0, k = 0): first cell and growth.
  const Index nr = t.n_cells() / 32;
  std::vector<Real> r;
  for (Index j = 0; j <= nr; ++j)
    r.push_back(t.points[32 * j].x());
  EXPECT_NEAR(r[1] - r[0], 0.005, 1e-15);
  EXPECT_EQ(r.back(), 5.0);
  for (Index j = 0; j + 2 <= nr; ++j) {
    EXPECT_LE((r[j + 2] - r[j + 1]) / (r[j + 1] - r[j]), 1.12 + 1e-12);
  }
  ASSERT_FALSE(g.notes.empty());
  EXPECT_NE(g.notes[0].find("growth ratio"), std::string::npos);
}

TEST(CircleOGrid, BodySurfaceIsTheClosedCylinder) {
  CircleOGridOptions o;
  o.n_around = 24;
  o.n_radial = 4;
  o.thickness = 2.0;
  o.n_z = 2;
  const GeneratedGrid g = make_circle_o_grid(o, "cyl");
  ASSERT_TRUE(g.body_surface.has_value());
  const SurfaceMesh& s = *g.body_surface;
  test::expect_closed_outward(s);
  EXPECT_EQ(s.triangles.size(), static_cast<std::size_t>(2 * 24 * 2 + 2 * 24));
  // The inscribed prism: polygon area times the thickness.
  const Real polygon = 0.5 * 24 * o.radius * o.radius * std::sin(2 * pi / 24);
  EXPECT_NEAR(s.enclosed_volume(), polygon * 2.0, 1e-12);
}

// The 2-D check: mesh area against π(Ro² − Ri²) on three grids refined
// by 2 in both directions; chord error makes this second order.
TEST(CircleOGrid, AreaConvergesAtSecondOrder) {
  const Real ri = 0.5, ro = 3.0, thickness = 0.25;
  const Real exact = pi * (ro * ro - ri * ri);
  Real error[3];
  for (int level = 0; level < 3; ++level) {
    CircleOGridOptions o;
    o.radius = ri;
    o.outer_radius = ro;
    o.n_around = 12 << level;
    o.n_radial = 4 << level;
    o.first_cell_height = 0.1 / (1 << level);
    o.thickness = thickness;
    const GeneratedGrid g = make_circle_o_grid(o, "cyl");
    const MeshGeometry geo = test::expect_valid_cells(g.topology);
    error[level] = std::abs(test::total_volume(geo) / thickness - exact) / exact;
  }
  const Real p1 = test::observed_order(error[0], error[1]);
  const Real p2 = test::observed_order(error[1], error[2]);
  std::printf("circle O-grid area: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", error[0],
              error[1], error[2], p1, p2);
  EXPECT_GE(p2, 1.8);
}

TEST(CircleOGrid, BadOptionsAreInputErrors) {
  using test::expect_input_error;
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.radius = 5.0;
        o.outer_radius = 2.0;
        make_circle_o_grid(o, "cyl");
      },
      {"grid 'cyl'", "outer_radius (2)", "radius (5)"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.radius = 0.0;
        make_circle_o_grid(o, "cyl");
      },
      {"radius"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.n_around = 2;
        make_circle_o_grid(o, "cyl");
      },
      {"n_around"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.first_cell_height = 10.0;
        make_circle_o_grid(o, "cyl");
      },
      {"first_cell_height"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.growth_ratio = 0.8;
        make_circle_o_grid(o, "cyl");
      },
      {"growth_ratio"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.n_z = 0;
        make_circle_o_grid(o, "cyl");
      },
      {"n_z"});
  expect_input_error(
      [] {
        CircleOGridOptions o;
        o.thickness = -1.0;
        make_circle_o_grid(o, "cyl");
      },
      {"thickness"});
}

}  // namespace
}  // namespace oversea
