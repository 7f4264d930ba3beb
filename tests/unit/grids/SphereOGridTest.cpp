#include "grids/SphereOGrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "GridChecks.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(SphereOGrid, CountsFollowTheFormula) {
  SphereOGridOptions o;
  o.n_per_edge = 4;
  o.n_radial = 3;
  o.first_cell_height = 0.1;
  const GeneratedGrid g = make_sphere_o_grid(o, "ball");
  const MeshTopology& t = g.topology;
  const Index n = 4, nr = 3, quads = 6 * n * n;
  EXPECT_EQ(t.n_points(), (quads + 2) * (nr + 1));
  EXPECT_EQ(t.n_cells(), quads * nr);
  // Lateral faces: one per shell edge (2 quads share each of 4 edges → 2 per
  // quad) per layer; shell faces between layers.
  EXPECT_EQ(t.n_internal_faces(), 2 * quads * nr + quads * (nr - 1));
  ASSERT_EQ(t.patches.size(), 2u);
  EXPECT_EQ(t.patches[0].name, "wall");
  EXPECT_EQ(t.patches[1].name, "outer");
  EXPECT_EQ(t.patches[0].n_faces, quads);
  EXPECT_EQ(t.patches[1].n_faces, quads);
  for (CellShape s : t.cell_shapes)
    EXPECT_EQ(s, CellShape::hexahedron);
  const MeshGeometry geo = test::expect_valid_cells(t);

  // No duplicate points (shared cube edges and corners merged), the wall
  // points on the sphere.
  for (Index a = 0; a < t.n_points(); ++a) {
    for (Index b = a + 1; b < t.n_points(); ++b) {
      ASSERT_GT((t.points[a] - t.points[b]).norm(), 1e-6) << "points " << a << " and " << b;
    }
  }
  for (Index a = 0; a < quads + 2; ++a)
    EXPECT_NEAR(t.points[a].norm(), o.radius, 1e-14);
  // The outer patch faces outward, the wall inward.
  for (const Patch& p : t.patches) {
    const Real sign = p.name == "outer" ? 1.0 : -1.0;
    for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
      EXPECT_GT(sign * geo.face_area[f].dot(geo.face_centre[f]), 0.0);
    }
  }
  ASSERT_TRUE(g.body_surface.has_value());
  test::expect_closed_outward(*g.body_surface);
  EXPECT_EQ(g.body_surface->triangles.size(), static_cast<std::size_t>(2 * quads));
}

TEST(SphereOGrid, GrowthLimitedLayers) {
  SphereOGridOptions o;
  o.n_per_edge = 3;
  o.radius = 1.0;
  o.outer_radius = 4.0;
  o.first_cell_height = 0.01;
  o.growth_ratio = 1.25;
  const GeneratedGrid g = make_sphere_o_grid(o, "ball");
  const Index n_shell = 6 * 9 + 2;
  const Index nr = g.topology.n_points() / n_shell - 1;
  std::vector<Real> r;
  for (Index j = 0; j <= nr; ++j)
    r.push_back(g.topology.points[j * n_shell].norm());
  EXPECT_NEAR(r[1] - r[0], 0.01, 1e-14);
  EXPECT_NEAR(r.back(), 4.0, 1e-14);
  for (Index j = 0; j + 2 <= nr; ++j) {
    EXPECT_LE((r[j + 2] - r[j + 1]) / (r[j + 1] - r[j]), 1.25 + 1e-9);
  }
  test::expect_valid_cells(g.topology);
}

// The geometry convergence: shell volume against 4/3·π(Ro³ − Ri³) and
// the body surface's volume against 4/3·π·R³ on three grids refined by 2 in
// every direction (second order expected: the faces are chords of the sphere).
TEST(SphereOGrid, VolumesConvergeAtSecondOrder) {
  const Real ri = 0.5, ro = 2.0;
  const Real shell = 4.0 / 3.0 * pi * (ro * ro * ro - ri * ri * ri);
  const Real ball = 4.0 / 3.0 * pi * ri * ri * ri;
  Real e_mesh[3], e_body[3];
  for (int level = 0; level < 3; ++level) {
    SphereOGridOptions o;
    o.radius = ri;
    o.outer_radius = ro;
    o.n_per_edge = 4 << level;
    o.n_radial = 2 << level;
    o.first_cell_height = 0.2 / (1 << level);
    const GeneratedGrid g = make_sphere_o_grid(o, "ball");
    const MeshGeometry geo = test::expect_valid_cells(g.topology);
    e_mesh[level] = std::abs(test::total_volume(geo) - shell) / shell;
    e_body[level] = std::abs(g.body_surface->enclosed_volume() - ball) / ball;
  }
  const Real pm1 = test::observed_order(e_mesh[0], e_mesh[1]);
  const Real pm2 = test::observed_order(e_mesh[1], e_mesh[2]);
  const Real pb1 = test::observed_order(e_body[0], e_body[1]);
  const Real pb2 = test::observed_order(e_body[1], e_body[2]);
  std::printf("sphere O-grid shell volume: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n",
              e_mesh[0], e_mesh[1], e_mesh[2], pm1, pm2);
  std::printf("sphere body surface volume: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n",
              e_body[0], e_body[1], e_body[2], pb1, pb2);
  EXPECT_GE(pm2, 1.8);
  EXPECT_GE(pb2, 1.8);
}

TEST(SphereOGrid, BadOptionsAreInputErrors) {
  using test::expect_input_error;
  expect_input_error(
      [] {
        SphereOGridOptions o;
        o.radius = 5.0;
        o.outer_radius = 2.0;
        make_sphere_o_grid(o, "sphere");
      },
      {"grid 'sphere': outer_radius (2) must exceed radius (5)"});
  expect_input_error(
      [] {
        SphereOGridOptions o;
        o.n_per_edge = 0;
        make_sphere_o_grid(o, "sphere");
      },
      {"n_per_edge"});
  expect_input_error(
      [] {
        SphereOGridOptions o;
        o.n_radial = -2;
        make_sphere_o_grid(o, "sphere");
      },
      {"n_radial"});
  expect_input_error(
      [] {
        SphereOGridOptions o;
        o.first_cell_height = -0.1;
        make_sphere_o_grid(o, "sphere");
      },
      {"first_cell_height"});
}

}  // namespace
}  // namespace oversea
