// The ship-hull grid (grids/ShipHullGrid.hpp): counts and patches for the
// whole section and for one side, the wall on the form, the symmetry planes
// flat, the first layer where asked, the closed body's volume converging
// at second order to the form's, and pole_spreading widening the outer
// layers' rings next to the poles.
#include "grids/ShipHullGrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

// The demo's tanker grid (cases/demo.yaml): its outer layers ahead of the bow
// are where second-order convection diverged with straight offsets.
ShipHullFormOptions demo_form() {
  ShipHullFormOptions f;
  f.length = 300.0;
  f.draught = 17.9;
  f.displacement = 161000.0;
  f.block_coefficient = 0.80;
  return f;
}

ShipHullGridOptions demo_grid() {
  ShipHullGridOptions o;
  o.n_axial = 64;
  o.n_around = 12;
  o.outer_distance = 30.0;
  o.first_cell_height = 0.2;
  o.growth_ratio = 1.3;
  o.sides = HullSides::y_positive;
  return o;
}

// Point (i, j, k) of a one-sided ship-hull grid: per layer the bow pole, the
// rings of stations 1 … n_axial − 1 (n_around + 1 points each), the stern
// pole (grids/PolarGrid.cpp's numbering).
Vec3 ring_point(const MeshTopology& t, const ShipHullGridOptions& o, Index i, Index j, Index k) {
  const Index ring = o.n_around + 1, per_layer = 2 + (o.n_axial - 1) * ring;
  const Index base = j * per_layer;
  if (i == 0)
    return t.points[base];
  if (i == o.n_axial)
    return t.points[base + per_layer - 1];
  return t.points[base + 1 + (i - 1) * ring + k];
}

// Smallest ratio, over the cells of layers j ≥ first_layer, of a cell's width
// around the section (its edges along k; a pole cell's on its ring side) to
// its length across the layers (its edges along j): the slivers next to the
// poles have it small.
Real worst_width_to_depth(const MeshTopology& t, const ShipHullGridOptions& o, Index first_layer) {
  const Index n_layers = t.n_cells() / (o.n_axial * o.n_around);
  Real worst = 1e300;
  for (Index j = first_layer; j < n_layers; ++j) {
    for (Index i = 0; i < o.n_axial; ++i) {
      for (Index k = 0; k < o.n_around; ++k) {
        Real width = 0, depth = 0;
        int n_width = 0;
        for (const Index ii : {i, i + 1}) {
          for (const Index jj : {j, j + 1}) {
            if (ii == 0 || ii == o.n_axial)
              continue;
            width += (ring_point(t, o, ii, jj, k + 1) - ring_point(t, o, ii, jj, k)).norm();
            ++n_width;
          }
          for (const Index kk : {k, k + 1})
            depth += (ring_point(t, o, ii, j + 1, kk) - ring_point(t, o, ii, j, kk)).norm();
        }
        worst = std::min(worst, (width / n_width) / (depth / 4));
      }
    }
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

TEST(ShipHullGrid, PoleSpreadingWidensTheRingsNextToThePoles) {
  const ShipHullForm hull{demo_form()};
  ShipHullGridOptions straight_options = demo_grid();
  straight_options.pole_spreading = 0;
  const ShipHullGridOptions leaning_options = demo_grid();  // the default
  ASSERT_GT(leaning_options.pole_spreading, 0.0);
  const GeneratedGrid straight = make_ship_hull_grid(hull, straight_options, "tanker");
  const GeneratedGrid leaning = make_ship_hull_grid(hull, leaning_options, "tanker");
  const MeshTopology& t = leaning.topology;
  ASSERT_EQ(t.n_cells(), straight.topology.n_cells());
  const MeshGeometry geo = test::expect_valid_cells(t);

  // Measured: straight offsets leave cells next to the bow pole 0.039 as wide
  // as deep, in the outer third of the layers (8 to 30 m out, where the demo
  // diverged) as well; leaning ones 0.086 over the whole grid (3 m off the
  // stern pole) and 0.119 in the outer third.
  const Index n_layers = t.n_cells() / (leaning_options.n_axial * leaning_options.n_around);
  const Real straight_all = worst_width_to_depth(straight.topology, straight_options, 0);
  const Real straight_outer =
      worst_width_to_depth(straight.topology, straight_options, 2 * n_layers / 3);
  const Real leaning_all = worst_width_to_depth(t, leaning_options, 0);
  const Real leaning_outer = worst_width_to_depth(t, leaning_options, 2 * n_layers / 3);
  EXPECT_LT(straight_all, 0.05);
  EXPECT_LT(straight_outer, 0.05);
  EXPECT_GT(leaning_all, 2 * straight_all);
  EXPECT_GT(leaning_outer, 2.5 * straight_outer);
  EXPECT_TRUE(test::has_note(leaning, "pole_spreading (1)"));
  EXPECT_TRUE(test::has_note(straight, "straight along the exact wall normals"));

  // The first layer is along the exact wall normal, as the straight offsets
  // are, for y+; on the parallel midbody, whose normals lie across the axis,
  // every layer is.
  const Index ring = leaning_options.n_around + 1;
  const Index per_layer = 2 + (leaning_options.n_axial - 1) * ring;
  for (Index p = 0; p < 2 * per_layer; ++p)
    EXPECT_LT((t.points[p] - straight.topology.points[p]).norm(), 1e-12) << "point " << p;
  const Index midship = leaning_options.n_axial / 2;
  for (Index j = 0; j <= n_layers; ++j) {
    for (Index k = 0; k < ring; ++k) {
      EXPECT_LT((ring_point(t, leaning_options, midship, j, k) -
                 ring_point(straight.topology, straight_options, midship, j, k))
                    .norm(),
                1e-9);
    }
  }
  // The symmetry planes stay planar: the waterplane on z = 0, the centreplane
  // on y = 0.
  for (const char* name : {"waterplane", "centreplane"}) {
    const Patch& patch = t.patches[static_cast<std::size_t>(t.find_patch(name))];
    const int axis = std::string(name) == "waterplane" ? 2 : 1;
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      EXPECT_NEAR(geo.face_centre[f][axis], 0.0, 1e-12) << name;
      EXPECT_NEAR(std::abs(geo.face_area[f].normalized()[axis]), 1.0, 1e-12) << name;
    }
  }
}

TEST(ShipHullGrid, PoleSpreadingNamesTheKeyAndKeepsCellsValid) {
  const ShipHullForm hull{demo_form()};
  // Even a lean far past any useful one turns the lines only in the plane
  // of their normal and the axis, and folds no cell (measured up to 1e4, on
  // forms from elliptic to boxy sections); a fold would be an InputError
  // naming the cell and pole_spreading.
  ShipHullGridOptions extreme = demo_grid();
  extreme.pole_spreading = 100;
  test::expect_valid_cells(make_ship_hull_grid(hull, extreme, "tanker").topology);
  for (const Real bad : {-0.5, std::nan("")}) {
    ShipHullGridOptions o = demo_grid();
    o.pole_spreading = bad;
    test::expect_input_error([&] { make_ship_hull_grid(hull, o, "tanker"); },
                             {"grid 'tanker'", "pole_spreading"});
  }
  const CaseDocument file = CaseDocument::parse(R"(generator:
  type: ship-hull
  hull: {length: 300, draught: 17.9, displacement: 161000}
  n_axial: 16
  n_around: 4
  outer_distance: 10
  first_cell_height: 0.5
  pole_spreading: -1
)",
                                                "tanker.yaml", {});
  test::expect_input_error([&] { generate_grid(file.root().section("generator"), "tanker"); },
                           {"tanker.yaml:8", "pole_spreading"});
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
