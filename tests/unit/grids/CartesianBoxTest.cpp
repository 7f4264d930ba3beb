#include "grids/CartesianBox.hpp"

#include <gtest/gtest.h>

#include "GridChecks.hpp"

namespace oversea {
namespace {

CartesianBoxOptions stretched_box() {
  CartesianBoxOptions o;
  o.x_min = -2.0;
  o.x_max = 3.0;
  o.y_min = 0.5;
  o.y_max = 1.75;
  o.z_min = -0.3;
  o.z_max = 0.1;
  o.nx = 5;
  o.ny = 4;
  o.nz = 3;
  o.x_spacing = {AxisSpacing::geometric, 1.3, 0.0};
  o.y_spacing = {AxisSpacing::both_ends, 1.0, 0.1};
  return o;
}

TEST(CartesianBox, CountsFollowTheFormula) {
  const CartesianBoxOptions o = stretched_box();
  const GeneratedGrid g = make_cartesian_box(o, "box");
  const MeshTopology& t = g.topology;
  const Index nx = o.nx, ny = o.ny, nz = o.nz;
  EXPECT_EQ(t.n_cells(), nx * ny * nz);
  EXPECT_EQ(t.n_points(), (nx + 1) * (ny + 1) * (nz + 1));
  EXPECT_EQ(t.n_internal_faces(), (nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1));
  EXPECT_EQ(t.n_faces() - t.n_internal_faces(), 2 * (ny * nz + nx * nz + nx * ny));
  ASSERT_EQ(t.patches.size(), 6u);
  const char* names[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  const Index sizes[] = {ny * nz, ny * nz, nx * nz, nx * nz, nx * ny, nx * ny};
  for (int p = 0; p < 6; ++p) {
    EXPECT_EQ(t.patches[p].name, names[p]);
    EXPECT_EQ(t.patches[p].n_faces, sizes[p]);
  }
  for (CellShape s : t.cell_shapes)
    EXPECT_EQ(s, CellShape::hexahedron);
  EXPECT_FALSE(g.body_surface.has_value());
  EXPECT_EQ(g.notes.size(), 3u);
}

TEST(CartesianBox, VolumeIsExactAndPatchesFaceOutward) {
  const CartesianBoxOptions o = stretched_box();
  const GeneratedGrid g = make_cartesian_box(o, "box");
  const MeshGeometry geo = test::expect_valid_cells(g.topology);
  const Real lx = o.x_max - o.x_min, ly = o.y_max - o.y_min, lz = o.z_max - o.z_min;
  EXPECT_NEAR(test::total_volume(geo), lx * ly * lz, 1e-12 * lx * ly * lz);

  // Each patch's area vectors sum to its face area times the outward axis.
  const Vec3 expected[] = {Vec3(-ly * lz, 0, 0), Vec3(ly * lz, 0, 0),  Vec3(0, -lx * lz, 0),
                           Vec3(0, lx * lz, 0),  Vec3(0, 0, -lx * ly), Vec3(0, 0, lx * ly)};
  for (int p = 0; p < 6; ++p) {
    const Patch& patch = g.topology.patches[p];
    Vec3 sum = Vec3::Zero();
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      sum += geo.face_area[f];
    }
    EXPECT_LT((sum - expected[p]).norm(), 1e-12) << patch.name;
  }
}

TEST(CartesianBox, StretchingPlacesNodesAsRequested) {
  const CartesianBoxOptions o = stretched_box();
  const GeneratedGrid g = make_cartesian_box(o, "box");
  // Nodes along the x axis (j = k = 0) are the first nx + 1 points.
  const auto& p = g.topology.points;
  EXPECT_EQ(p[0].x(), o.x_min);
  EXPECT_EQ(p[o.nx].x(), o.x_max);
  for (Index i = 0; i + 2 <= o.nx; ++i) {
    const Real h0 = p[i + 1].x() - p[i].x(), h1 = p[i + 2].x() - p[i + 1].x();
    EXPECT_NEAR(h1 / h0, 1.3, 1e-12);
  }
  // y: both ends 0.1 m.
  const Index row = o.nx + 1;
  EXPECT_NEAR(p[row].y() - p[0].y(), 0.1, 1e-12);
  EXPECT_NEAR(p[o.ny * row].y() - p[(o.ny - 1) * row].y(), 0.1, 1e-12);
}

TEST(CartesianBox, TwoDimensionalHasOneLayerAndFrontBack) {
  CartesianBoxOptions o;
  o.nx = 6;
  o.ny = 3;
  o.nz = 7;  // ignored
  o.z_max = 0.1;
  o.two_d = true;
  const GeneratedGrid g = make_cartesian_box(o, "plane");
  EXPECT_EQ(g.topology.n_cells(), 18);
  EXPECT_EQ(test::patch_size(g.topology, "back"), 18);
  EXPECT_EQ(test::patch_size(g.topology, "front"), 18);
  EXPECT_EQ(test::patch_size(g.topology, "z_min"), -1);
  EXPECT_EQ(test::patch_size(g.topology, "z_max"), -1);
  const MeshGeometry geo = test::expect_valid_cells(g.topology);
  EXPECT_NEAR(test::total_volume(geo), 0.1, 1e-14);
  // Back is z_min: its area vectors point to −z.
  const Patch& back = g.topology.patches[g.topology.find_patch("back")];
  EXPECT_LT(geo.face_area[back.first_face].z(), 0.0);
}

TEST(CartesianBox, BadOptionsAreInputErrors) {
  using test::expect_input_error;
  expect_input_error(
      [] {
        CartesianBoxOptions o;
        o.x_max = -1;
        make_cartesian_box(o, "bg");
      },
      {"grid 'bg'", "x_max", "x_min"});
  expect_input_error(
      [] {
        CartesianBoxOptions o;
        o.ny = 0;
        make_cartesian_box(o, "bg");
      },
      {"ny"});
  expect_input_error(
      [] {
        CartesianBoxOptions o;
        o.z_spacing = {AxisSpacing::geometric, -1.0, 0.0};
        make_cartesian_box(o, "bg");
      },
      {"z_spacing", "growth_ratio"});
  expect_input_error(
      [] {
        CartesianBoxOptions o;
        o.x_spacing = {AxisSpacing::both_ends, 1.0, 0.5};
        make_cartesian_box(o, "bg");
      },
      {"x_spacing", "first_cell_height"});
  expect_input_error(
      [] {
        CartesianBoxOptions o;
        o.two_d = true;
        o.z_min = 1;
        make_cartesian_box(o, "bg");
      },
      {"z_max"});
}

}  // namespace
}  // namespace oversea

namespace oversea {
namespace {

// A flat plate from x = 0 on the y_min side of a 2-D box that starts at
// x = −0.5: the side's faces ahead of it form one patch, the rest another.
TEST(CartesianBox, SplitSidesDivideTheirFacesAtTheCoordinate) {
  CartesianBoxOptions o;
  o.x_min = -0.5;
  o.x_max = 2.0;
  o.nx = 10;
  o.ny = 4;
  o.nz = 1;
  o.two_d = true;
  o.splits.push_back({"y_min", 0, 0.0, "symmetry_ahead", "plate"});
  const GeneratedGrid g = make_cartesian_box(o, "box");
  const MeshTopology& t = g.topology;
  const int ahead = t.find_patch("symmetry_ahead"), plate = t.find_patch("plate");
  ASSERT_GE(ahead, 0);
  ASSERT_GE(plate, 0);
  EXPECT_EQ(t.find_patch("y_min"), -1);
  EXPECT_EQ(t.patches[ahead].n_faces, 2);  // cells of 0.25 m: two ahead of x = 0
  EXPECT_EQ(t.patches[plate].n_faces, 8);
  for (const int p : {ahead, plate}) {
    for (Index f = t.patches[p].first_face; f < t.patches[p].first_face + t.patches[p].n_faces;
         ++f) {
      Real x = 0;
      for (Index k = t.face_vertex_offsets[f]; k < t.face_vertex_offsets[f + 1]; ++k)
        x += t.points[t.face_vertices[k]].x() / t.face_size(f);
      EXPECT_EQ(x < 0.0, p == ahead) << "face " << f;
    }
  }
  CartesianBoxOptions bad = o;
  bad.splits[0].at = 5.0;  // beyond the side: no face above
  EXPECT_THROW(make_cartesian_box(bad, "box"), InputError);
  bad = o;
  bad.splits[0].axis = 1;  // across the side
  EXPECT_THROW(make_cartesian_box(bad, "box"), InputError);
  bad = o;
  bad.splits[0].patch = "bottom";
  EXPECT_THROW(make_cartesian_box(bad, "box"), InputError);
}

}  // namespace
}  // namespace oversea
