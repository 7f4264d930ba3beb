// The sail and fin grid (grids/AppendageGrid.hpp): counts with the folded
// ends, valid cells, the closed body, its volume converging at second order
// to the form's, the first layer where asked, and the case section.
#include "grids/AppendageGrid.hpp"

#include <gtest/gtest.h>

#include <string>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

AppendageFormOptions fin() {
  AppendageFormOptions o;  // a tapered tail fin
  o.chord = 4.0;
  o.thickness_ratio = 0.15;
  o.span = 3.0;
  o.taper = 0.7;
  o.root_depth = 0.5;
  return o;
}

AppendageGridOptions small_grid() {
  AppendageGridOptions o;
  o.n_span = 16;
  o.n_around = 24;
  o.n_radial = 4;
  o.first_cell_height = 0.01;
  o.outer_distance = 0.8;
  return o;
}

TEST(AppendageGrid, CountsFoldsAndValidCells) {
  const AppendageForm form(fin());
  const AppendageGridOptions o = small_grid();
  const GeneratedGrid g = make_appendage_grid(form, o, "fin");
  const MeshTopology& t = g.topology;
  const Index n = o.n_span, k = o.n_around, m = o.n_radial;
  EXPECT_EQ(t.n_cells(), n * k * m);
  for (CellShape s : t.cell_shapes)
    EXPECT_EQ(s, CellShape::hexahedron);
  // Each folded end has k/2 + 1 points per layer: the sides share them.
  EXPECT_EQ(t.n_points(), ((n - 1) * k + 2 * (k / 2 + 1)) * (m + 1));
  EXPECT_EQ(test::patch_size(t, "wall"), n * k);
  EXPECT_EQ(test::patch_size(t, "outer"), n * k);
  ASSERT_EQ(t.patches.size(), 2u);  // nothing left open at the folds
  test::expect_valid_cells(t);
  ASSERT_TRUE(g.body_surface.has_value());
  test::expect_closed_outward(*g.body_surface);
  // The tip's points lie on the tip plane, on the chord line.
  const Index per_layer = (n - 1) * k + 2 * (k / 2 + 1);
  for (Index p = per_layer - (k / 2 + 1); p < per_layer; ++p) {
    EXPECT_NEAR(t.points[p].z(), 3.0, 1e-12);
    EXPECT_NEAR(t.points[p].y(), 0.0, 1e-12);
    // The first layer sits first_cell_height above, along the tip's normal.
    EXPECT_NEAR((t.points[per_layer + p] - t.points[p]).norm(), 0.01, 1e-12);
  }
}

TEST(AppendageGrid, OneSideEndsOnTheChordPlane) {
  const AppendageForm form(fin());
  for (HullSides sides : {HullSides::y_negative, HullSides::y_positive}) {
    AppendageGridOptions o = small_grid();
    o.sides = sides;
    const GeneratedGrid g = make_appendage_grid(form, o, "fin");
    const MeshTopology& t = g.topology;
    const Index n = o.n_span, half = o.n_around / 2, m = o.n_radial;
    EXPECT_EQ(t.n_cells(), n * half * m);
    // Cut at the leading and trailing edges along the span, and at both folds.
    EXPECT_EQ(test::patch_size(t, "symmetry"), (2 * n + 2 * half) * m);
    const MeshGeometry geo = test::expect_valid_cells(t);
    const Real side = sides == HullSides::y_negative ? -1.0 : 1.0;
    for (Index c = 0; c < t.n_cells(); ++c)
      EXPECT_GT(side * geo.cell_centre[c].y(), 0.0);
    const Patch& cut = t.patches[static_cast<std::size_t>(t.find_patch("symmetry"))];
    for (Index f = cut.first_face; f < cut.first_face + cut.n_faces; ++f) {
      EXPECT_NEAR(geo.face_centre[f].y(), 0.0, 1e-12);
      EXPECT_NEAR(geo.face_area[f].normalized().y(), -side, 1e-9);
    }
    // The body is the whole fin.
    test::expect_closed_outward(*g.body_surface);
    const GeneratedGrid whole = make_appendage_grid(form, small_grid(), "fin");
    EXPECT_NEAR(g.body_surface->enclosed_volume(), whole.body_surface->enclosed_volume(), 1e-12);
  }
}

TEST(AppendageGrid, BodyVolumeConvergesAtSecondOrder) {
  const AppendageForm form(fin());
  Real volume[3];
  for (int level = 0; level < 3; ++level) {
    AppendageGridOptions o = small_grid();
    o.n_span = 24 << level;
    o.n_around = 32 << level;
    o.n_radial = 1;
    o.first_cell_height = o.outer_distance = 0.02;  // only the wall matters here
    volume[level] = make_appendage_grid(form, o, "fin").body_surface->enclosed_volume();
  }
  const Real v = test::expect_second_order(volume, "enclosed volume");
  EXPECT_NEAR(v / form.volume(), 1.0, 1e-4);
}

TEST(AppendageGrid, EllipticCapGridIsValidAndItsVolumeConverges) {
  // SUBOFF's sail: its cap's crest, the fold, rises and falls with the
  // thickness.
  AppendageFormOptions sail;
  sail.profile = SectionProfile::suboff_sail;
  sail.chord = 0.3683;
  sail.span = 0.27625;
  sail.tip_cap = 0.016669;
  sail.tip_cap_shape = TipCapShape::elliptic;
  sail.root_depth = 0.02;
  const AppendageForm form(sail);
  AppendageGridOptions o;
  o.n_span = 32;
  o.n_around = 48;
  o.first_cell_height = 0.001;
  o.outer_distance = 0.05;
  const GeneratedGrid g = make_appendage_grid(form, o, "sail");
  test::expect_valid_cells(g.topology);
  test::expect_closed_outward(*g.body_surface);
  Real volume[3];
  for (int level = 0; level < 3; ++level) {
    AppendageGridOptions fine = o;
    fine.n_span = 24 << level;
    fine.n_around = 32 << level;
    fine.n_radial = 1;
    fine.first_cell_height = fine.outer_distance = 0.001;
    volume[level] = make_appendage_grid(form, fine, "sail").body_surface->enclosed_volume();
  }
  const Real v = test::expect_second_order(volume, "enclosed volume");
  EXPECT_NEAR(v / form.volume(), 1.0, 1e-4);
}

// A sail's generator section: `section` the inline section map's keys.
GeneratedGrid sail_from_case(const std::string& section, int n_around = 16, int n_radial = 3) {
  const CaseDocument file = CaseDocument::parse(
      "generator:\n  type: naca-appendage\n  section: {chord: 12.0, thickness_ratio: 0.20, "
      "span: 6.857" +
          section + "}\n  n_span: 12\n  n_around: " + std::to_string(n_around) +
          "\n  outer_distance: 2.0\n  first_cell_height: 0.05\n  n_radial: " +
          std::to_string(n_radial) + "\n",
      "sail.yaml", {});
  return generate_grid(file.root().section("generator"), "sail");
}

TEST(AppendageGrid, CaseSectionBuildsTheGrid) {
  EXPECT_EQ(sail_from_case(", root_depth: 1.0").topology.n_cells(), 12 * 16 * 3);
  test::expect_input_error([&] { sail_from_case("", 17); },
                           {"grid 'sail'", "n_around (17)", "even"});
  test::expect_input_error([&] { sail_from_case(", tip_cap: 3.5"); }, {"sail.yaml:3", "tip_cap"});
  EXPECT_TRUE(test::has_note(sail_from_case(", tip_cap_shape: elliptic"),
                             "elliptic cap, 1.2 m high at the thickest point"));
  test::expect_input_error([&] { sail_from_case(", tip_cap_shape: round"); },
                           {"sail.yaml:3", "tip_cap_shape", "elliptic"});
}

}  // namespace
}  // namespace oversea
