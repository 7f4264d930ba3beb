// The ship-hull grid (grids/ShipHullGrid.hpp): counts and patches for the
// whole section and for one side, the wall on the form, the symmetry planes
// flat, the first layer where asked, and the closed body's volume converging
// at second order to the form's.
#include "grids/ShipHullGrid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

ShipHullGridOptions small_grid(HullSides sides) {
  ShipHullGridOptions o;
  o.n_axial = 24;
  o.n_around = sides == HullSides::both ? 12 : 6;
  o.n_radial = 4;
  o.first_cell_height = 0.5;
  o.outer_distance = 10.0;
  o.sides = sides;
  return o;
}

// Largest |F − 1| of the implicit section form over the points.
Real worst_form_residual(const ShipHullForm& hull, const std::vector<Vec3>& points) {
  Real worst = 0;
  for (const Vec3& p : points) {
    const Real b = hull.half_breadth(p.x()), d = hull.depth(p.x());
    if (b == 0 || d == 0)
      continue;  // the poles
    const Real n = hull.section_exponent(p.x());
    worst =
        std::max(worst, std::abs(std::pow(std::abs(p.y()) / b, n) + std::pow(p.z() / d, n) - 1));
  }
  return worst;
}

TEST(ShipHullGrid, WholeSectionCountsPatchesAndWall) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  const ShipHullGridOptions o = small_grid(HullSides::both);
  const GeneratedGrid g = make_ship_hull_grid(hull, o, "tanker");
  const MeshTopology& t = g.topology;
  const Index n = o.n_axial, k = o.n_around, m = o.n_radial;
  EXPECT_EQ(t.n_cells(), n * k * m);
  EXPECT_EQ(t.n_points(), (2 + (n - 1) * (k + 1)) * (m + 1));
  EXPECT_EQ(test::patch_size(t, "wall"), n * k);
  EXPECT_EQ(test::patch_size(t, "outer"), n * k);
  EXPECT_EQ(test::patch_size(t, "waterplane"), 2 * n * m);
  EXPECT_EQ(test::patch_size(t, "centreplane"), -1);
  const MeshGeometry geo = test::expect_valid_cells(t);
  // The sea surface is flat: every waterplane face on z = 0, facing up (−z).
  const Patch& water = t.patches[static_cast<std::size_t>(t.find_patch("waterplane"))];
  for (Index f = water.first_face; f < water.first_face + water.n_faces; ++f) {
    EXPECT_NEAR(geo.face_centre[f].z(), 0.0, 1e-12);
    EXPECT_LT(geo.face_area[f].z(), 0.0);
    EXPECT_NEAR(geo.face_area[f].normalized().z(), -1.0, 1e-12);
  }
  ASSERT_TRUE(g.body_surface.has_value());
  test::expect_closed_outward(*g.body_surface);
  EXPECT_LT(worst_form_residual(hull, g.body_surface->points), 1e-9);
  // The first layer sits first_cell_height off the wall along its normal.
  const Index per_layer = 2 + (n - 1) * (k + 1);
  for (Index p = 0; p < per_layer; p += 7) {
    const Real gap = (t.points[per_layer + p] - t.points[p]).norm();
    EXPECT_NEAR(gap, o.first_cell_height, 1e-9);
  }
}

TEST(ShipHullGrid, OneSideEndsOnTheCentreplane) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  for (HullSides sides : {HullSides::y_positive, HullSides::y_negative}) {
    const ShipHullGridOptions o = small_grid(sides);
    const GeneratedGrid g = make_ship_hull_grid(hull, o, "tanker");
    const MeshTopology& t = g.topology;
    const Index n = o.n_axial, m = o.n_radial;
    EXPECT_EQ(test::patch_size(t, "waterplane"), n * m);
    EXPECT_EQ(test::patch_size(t, "centreplane"), n * m);
    const MeshGeometry geo = test::expect_valid_cells(t);
    const Patch& centre = t.patches[static_cast<std::size_t>(t.find_patch("centreplane"))];
    const Real side = sides == HullSides::y_positive ? 1.0 : -1.0;
    for (Index f = centre.first_face; f < centre.first_face + centre.n_faces; ++f) {
      EXPECT_NEAR(geo.face_centre[f].y(), 0.0, 1e-12);
      EXPECT_NEAR(geo.face_area[f].normalized().y(), -side, 1e-12);  // out of the grid
    }
    for (Index c = 0; c < t.n_cells(); ++c)
      EXPECT_GT(side * geo.cell_centre[c].y(), 0.0);
    // The body is the whole hull, and the half's wall points are its points.
    test::expect_closed_outward(*g.body_surface);
    const GeneratedGrid whole = make_ship_hull_grid(hull, small_grid(HullSides::both), "tanker");
    EXPECT_NEAR(g.body_surface->enclosed_volume(), whole.body_surface->enclosed_volume(),
                1e-9 * whole.body_surface->enclosed_volume());
    const auto& body = g.body_surface->points;
    const auto& wall = t.points;
    for (Index p = 0; p < 2 + (n - 1) * (o.n_around + 1); p += 5) {
      Real nearest = 1e300;
      for (const Vec3& q : body)
        nearest = std::min(nearest, (q - wall[p]).norm());
      EXPECT_LT(nearest, 1e-9);
    }
  }
}

TEST(ShipHullGrid, BodyVolumeConvergesAtSecondOrder) {
  const ShipHullForm hull{ShipHullFormOptions{}};
  Real volume[3], area[3];
  for (int level = 0; level < 3; ++level) {
    ShipHullGridOptions o = small_grid(HullSides::both);
    o.n_axial = 32 << level;
    o.n_around = 16 << level;
    o.n_radial = 1;
    const GeneratedGrid g = make_ship_hull_grid(hull, o, "tanker");
    volume[level] = g.body_surface->enclosed_volume();
    area[level] = g.body_surface->area();
  }
  const Real v = test::expect_second_order(volume, "enclosed volume");
  EXPECT_NEAR(v / hull.volume(), 1.0, 1e-4);
  test::expect_second_order(area, "surface area");
}

TEST(ShipHullGrid, CaseSectionBuildsTheGrid) {
  const CaseDocument file = CaseDocument::parse(R"(generator:
  type: ship-hull
  hull: {length: 300, draught: 17.9, displacement: 161000, block_coefficient: 0.8}
  n_axial: 16
  n_around: 4
  outer_distance: 10
  first_cell_height: 0.5
  n_radial: 3
  sides: y-negative
)",
                                                "tanker.yaml", {});
  const GeneratedGrid g = generate_grid(file.root().section("generator"), "tanker");
  EXPECT_EQ(g.topology.n_cells(), 16 * 4 * 3);
  EXPECT_EQ(test::patch_size(g.topology, "centreplane"), 16 * 3);
  const CaseDocument both = CaseDocument::parse(R"(generator:
  type: ship-hull
  hull: {beam: 40, displacement: 161000}
  n_axial: 16
  n_around: 4
  outer_distance: 10
  first_cell_height: 0.5
)",
                                                "tanker.yaml", {});
  test::expect_input_error([&] { generate_grid(both.root().section("generator"), "tanker"); },
                           {"tanker.yaml:3", "either beam or displacement"});
  const CaseDocument bad = CaseDocument::parse(R"(generator:
  type: ship-hull
  hull: {block_coefficient: 0.35}
  n_axial: 16
  n_around: 4
  outer_distance: 10
  first_cell_height: 0.5
)",
                                               "tanker.yaml", {});
  test::expect_input_error([&] { generate_grid(bad.root().section("generator"), "tanker"); },
                           {"tanker.yaml:3", "hull", "smallest"});
}

}  // namespace
}  // namespace oversea
