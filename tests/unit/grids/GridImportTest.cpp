// The case's `import:` section: both formats read relative to the case
// directory, patches mapped, coordinates scaled, a closed wall made the body
// surface, and bad options or files reported at the case key and in the file.
#include "grids/GridImport.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "GridChecks.hpp"
#include "ScratchDirectory.hpp"
#include "core/CaseFile.hpp"
#include "grids/CartesianBox.hpp"
#include "grids/GmshFile.hpp"
#include "grids/Plot3dFile.hpp"
#include "grids/SphereOGrid.hpp"

namespace oversea {
namespace {

// Imports the first grid of a case whose text is `yaml`, files in `dir`.
GeneratedGrid import_first(const std::string& yaml, const std::filesystem::path& dir) {
  const CaseDocument doc = CaseDocument::parse(yaml, "case.yaml");
  const CaseSection grid = doc.root().sections("grids")[0];
  return import_grid(grid.section("import"), "g", dir);
}

// Two unit cubes side by side as a two-block formatted Plot3D file.
void write_two_cubes(const std::filesystem::path& file) {
  std::vector<StructuredBlock> blocks;
  for (Real x0 : {0.0, 1.0}) {
    CartesianBoxOptions o;
    o.x_min = x0, o.x_max = x0 + 1;
    o.nx = o.ny = o.nz = 2;
    StructuredBlock b;
    b.dims = {3, 3, 3};
    b.points = make_cartesian_box(o, "cube").topology.points;
    blocks.push_back(b);
  }
  write_plot3d(file, blocks, Plot3dForm::formatted);
}

TEST(GridImport, Plot3dWithMappedPatchesAndScale) {
  test::ScratchDirectory dir;
  std::filesystem::create_directory(dir.path() / "data");
  write_two_cubes(dir.path() / "data" / "cubes.p3d");
  const GeneratedGrid g = import_first(R"(grids:
  - name: g
    import:
      format: plot3d
      file: data/cubes.p3d
      scale: 0.5
      patches:
        - {block: 1, face: imin, patch: inlet}
        - {block: 2, face: imax, patch: outlet}
      default_patch: walls
)",
                                       dir.path());
  const MeshTopology& t = g.topology;
  EXPECT_EQ(t.n_cells(), 16);
  EXPECT_EQ(t.n_points(), 27 + 18);
  EXPECT_NEAR(test::total_volume(test::expect_valid_cells(t)), 2 * 0.125, 1e-14);
  ASSERT_EQ(t.patches.size(), 3u);
  EXPECT_EQ(test::patch_size(t, "inlet"), 4);
  EXPECT_EQ(test::patch_size(t, "outlet"), 4);
  EXPECT_EQ(test::patch_size(t, "walls"), 4 * 4 * 2);
  EXPECT_TRUE(test::has_note(g, "(Plot3D, formatted, told from the file)"));
  EXPECT_TRUE(test::has_note(g, "coordinates scaled by 0.5"));
  EXPECT_TRUE(test::has_note(g, "no body surface: no patch named wall"));
  EXPECT_FALSE(g.body_surface.has_value());
}

TEST(GridImport, GmshWallBecomesTheBodySurface) {
  test::ScratchDirectory dir;
  SphereOGridOptions o;
  o.n_per_edge = 3;
  o.n_radial = 2;
  o.first_cell_height = 0.1;
  const GeneratedGrid sphere = make_sphere_o_grid(o, "ball");
  write_gmsh(dir.path() / "ball.msh", sphere.topology);
  const GeneratedGrid g = import_first(R"(grids:
  - name: g
    import: {format: gmsh, file: ball.msh, scale: 2}
)",
                                       dir.path());
  EXPECT_EQ(g.topology.n_cells(), sphere.topology.n_cells());
  ASSERT_TRUE(g.body_surface.has_value());
  test::expect_closed_outward(*g.body_surface);
  // Scaled by 2 in length: 8 times the volume of the (faceted) wall.
  EXPECT_NEAR(g.body_surface->enclosed_volume(), 8 * sphere.body_surface->enclosed_volume(),
              0.02 * 8 * sphere.body_surface->enclosed_volume());
  EXPECT_TRUE(test::has_note(g, "body surface: patch wall"));

  // The outer sphere's faces close too, but around the domain, not a body.
  std::string yaml = R"(grids:
  - name: g
    import: {format: gmsh, file: ball.msh}
)";
  MeshTopology renamed = sphere.topology;
  renamed.patches[0].name = "inner";
  renamed.patches[1].name = "wall";
  write_gmsh(dir.path() / "ball.msh", renamed);
  const GeneratedGrid inverted = import_first(yaml, dir.path());
  EXPECT_FALSE(inverted.body_surface.has_value());
  EXPECT_TRUE(test::has_note(inverted, "no body surface: patch wall does not enclose a body"));
}

TEST(GridImport, ErrorsNameTheCaseKeyAndTheGridFile) {
  test::ScratchDirectory dir;
  write_two_cubes(dir.path() / "cubes.p3d");
  dir.write("bad.p3d", "1\n2 2\n");
  auto expect_error = [&](const std::string& import, std::initializer_list<const char*> needles) {
    const std::string yaml = "grids:\n  - name: g\n    import:\n" + import;
    test::expect_input_error([&] { import_first(yaml, dir.path()); }, needles);
  };
  expect_error(
      "      format: plot3d\n      file: cubes.p3d\n      patches:\n"
      "        - {block: 3, face: kmin, patch: wall}\n",
      {"case.yaml:7:12: grids[0].import.patches[0].block: block 3 does not exist",
       "has 2 block(s)"});
  expect_error(
      "      format: plot3d\n      file: cubes.p3d\n      patches:\n"
      "        - {block: 1, face: kmin, patch: a}\n"
      "        - {block: 1, face: kmin, patch: b}\n",
      {"case.yaml:8:", "grids[0].import.patches[1]: block 1 kmin already goes to patch 'a'"});
  expect_error(
      "      format: plot3d\n      file: cubes.p3d\n      patches:\n"
      "        - {block: 1, face: top, patch: a}\n",
      {"case.yaml:7:", "patches[0].face: unknown face 'top'", "imin"});
  expect_error("      format: plot3d\n      file: bad.p3d\n",
               {"case.yaml:5:7: grids[0].import.file: ", "bad.p3d:2: expected 3 block dimensions"});
  expect_error("      format: plot3d\n      file: missing.p3d\n",
               {"case.yaml:5:7: grids[0].import.file: cannot read grid file", "missing.p3d"});
  expect_error("      format: gmsh\n      file: x.msh\n      plot3d_form: formatted\n",
               {"case.yaml:6:", "grids[0].import.plot3d_form: only for format plot3d"});
  expect_error("      format: plot3d\n      file: cubes.p3d\n      plot3d_form: binary\n",
               {"case.yaml:5:7: grids[0].import.file: ", "cubes.p3d: byte 0:"});
  expect_error("      format: cgns\n      file: x\n", {"case.yaml:4", "plot3d, gmsh"});
  expect_error("      format: plot3d\n      file: cubes.p3d\n      scael: 2\n",
               {"case.yaml:6", "scael", "scale"});
}

}  // namespace
}  // namespace oversea
