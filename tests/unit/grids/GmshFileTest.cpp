// Gmsh MSH 4.1: our writer's files read back to the same grid, a file in
// Gmsh's own conventions (its prism order, physical groups, parametric
// nodes, points and lines, extra sections) is read right, and every
// malformed file fails with its name and line.
#include "grids/GmshFile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "GridChecks.hpp"
#include "ScratchDirectory.hpp"
#include "grids/BodyOfRevolution.hpp"

namespace oversea {
namespace {

std::map<CellShape, Index> shape_counts(const MeshTopology& t) {
  std::map<CellShape, Index> counts;
  for (CellShape s : t.cell_shapes)
    ++counts[s];
  return counts;
}

std::vector<Real> sorted_volumes(const MeshGeometry& g) {
  std::vector<Real> v = g.cell_volume;
  std::sort(v.begin(), v.end());
  return v;
}

TEST(GmshFile, RoundTripsBodyOfRevolutionWithPrismsAndHexahedra) {
  BodyOfRevolutionOptions o;
  o.n_axial = 12;
  o.n_around = 8;
  o.n_radial = 4;
  o.outer_distance = 0.5;
  o.first_cell_height = 0.01;
  const GeneratedGrid original =
      make_body_of_revolution(RadiusProfile::spheroid(1.0, 0.2, 0.0), o, "spheroid");
  const MeshTopology& a = original.topology;
  ASSERT_GT(shape_counts(a)[CellShape::prism], 0);

  test::ScratchDirectory dir;
  const auto file = dir.path() / "spheroid.msh";
  write_gmsh(file, a);
  const GeneratedGrid read = read_gmsh(file, "unused", "spheroid");
  const MeshTopology& b = read.topology;

  EXPECT_EQ(b.points, a.points);  // every point used, kept in order
  EXPECT_EQ(b.n_cells(), a.n_cells());
  EXPECT_EQ(shape_counts(b), shape_counts(a));
  EXPECT_EQ(b.n_internal_faces(), a.n_internal_faces());
  ASSERT_EQ(b.patches.size(), a.patches.size());
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    EXPECT_EQ(b.patches[p].name, a.patches[p].name);
    EXPECT_EQ(b.patches[p].n_faces, a.patches[p].n_faces);
  }
  const MeshGeometry ga = compute_geometry(a);
  const MeshGeometry gb = test::expect_valid_cells(b);
  const auto va = sorted_volumes(ga), vb = sorted_volumes(gb);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t c = 0; c < va.size(); ++c)
    EXPECT_NEAR(vb[c], va[c], 1e-14 * va.back());
  EXPECT_NEAR(test::total_volume(gb), test::total_volume(ga), 1e-12 * test::total_volume(ga));
  // Prisms are written in Gmsh's order and read back: no cell seen inverted.
  EXPECT_FALSE(test::has_note(read, "inverted"));
}

// A prism (Gmsh order: its first triangle counter-clockwise seen from the
// second), a tetrahedron on its top, a hexahedron beside it and a pyramid
// under the hexahedron; sparse node blocks, one parametric; a point and a
// line element; a named, an unnamed and no physical group on surfaces, and
// an interior surface.
const char* k_gmsh_file = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Comments
written by hand
$EndComments
$PhysicalNames
2
2 1 "wall"
3 100 "fluid"
$EndPhysicalNames
$Entities
1 1 4 1
1 0 0 0 0
1 0 0 0 1 0 0 0 2 1 -1
1 0 0 0 1 1 0 1 1 0
2 0 -1 0 0 0 1 1 7 0
3 0 0 1 1 1 2 0 0
4 0 0 0 1 0 1 1 1 0
1 0 -1 -0.7 1 1 2 1 100 4 1 2 3 4
$EndEntities
$Nodes
3 12 1 12
0 1 0 1
1
0 0 0
2 1 1 2
2
3
1 0 0 0.5 0.5
0 1 0 0.1 0.2
3 1 0 9
4
5
6
7
8
9
10
11
12
0 0 1
1 0 1
0 1 1
0.2 0.2 2
0 -1 0
1 -1 0
0 -1 1
1 -1 1
0.5 -0.5 -0.7
$EndNodes
$Elements
10 10 1 10
0 1 15 1
1 1
1 1 1 1
2 1 2
2 1 2 1
3 1 2 3
2 2 3 1
4 8 1 4 10
2 3 2 1
5 4 5 7
2 4 3 1
6 1 2 5 4
3 1 6 1
7 1 2 3 4 5 6
3 1 4 1
8 4 5 6 7
3 1 5 1
9 8 9 2 1 10 11 5 4
3 1 7 1
10 8 1 2 9 12
$EndElements
)";

TEST(GmshFile, ReadsGmshConventionsAndPhysicalGroups) {
  const GeneratedGrid g = parse_gmsh(k_gmsh_file, "four.msh", "outer", "four");
  const MeshTopology& t = g.topology;
  EXPECT_EQ(t.n_points(), 12);
  ASSERT_EQ(t.n_cells(), 4);
  EXPECT_EQ(t.cell_shapes[0], CellShape::prism);
  EXPECT_EQ(t.cell_shapes[1], CellShape::tetrahedron);
  EXPECT_EQ(t.cell_shapes[2], CellShape::hexahedron);
  EXPECT_EQ(t.cell_shapes[3], CellShape::pyramid);
  EXPECT_EQ(t.n_internal_faces(), 3);
  const MeshGeometry geo = test::expect_valid_cells(t);
  EXPECT_NEAR(geo.cell_volume[0], 0.5, 1e-15);
  EXPECT_NEAR(geo.cell_volume[1], 1.0 / 6, 1e-15);
  EXPECT_NEAR(geo.cell_volume[2], 1.0, 1e-15);
  EXPECT_NEAR(geo.cell_volume[3], 0.7 / 3, 1e-15);
  ASSERT_EQ(t.patches.size(), 3u);
  EXPECT_EQ(t.patches[0].name, "wall");
  EXPECT_EQ(t.patches[0].n_faces, 1);
  EXPECT_EQ(t.patches[1].name, "physical_7");
  EXPECT_EQ(t.patches[1].n_faces, 1);
  EXPECT_EQ(t.patches[2].name, "outer");
  EXPECT_EQ(t.patches[2].n_faces, 12);
  EXPECT_TRUE(
      test::has_note(g, "1 faces of physical surface 'wall' lie inside the volume: ignored"));
  EXPECT_TRUE(test::has_note(g, "skipped section $Comments (line 4)"));
  EXPECT_FALSE(test::has_note(g, "inverted"));

  // A hexahedron listed mirrored is reordered, and said so.
  std::string mirrored = k_gmsh_file;
  const std::string hex = "9 8 9 2 1 10 11 5 4";
  mirrored.replace(mirrored.find(hex), hex.size(), "9 8 1 2 9 10 4 5 11");
  const GeneratedGrid m = parse_gmsh(mirrored, "four.msh", "outer", "four");
  test::expect_valid_cells(m.topology);
  EXPECT_TRUE(test::has_note(m, "1 cells stored inverted, reordered to positive volume"));
}

// One tetrahedron, its z = 0 face in unnamed physical group 5.
const char* k_tet_lines[] = {"$MeshFormat",
                             "4.1 0 8",
                             "$EndMeshFormat",
                             "$Entities",
                             "0 0 1 1",
                             "1 0 0 0 1 1 0 1 5 0",
                             "1 0 0 0 1 1 1 0 1 1",
                             "$EndEntities",
                             "$Nodes",
                             "1 4 1 4",
                             "3 1 0 4",
                             "1",
                             "2",
                             "3",
                             "4",
                             "0 0 0",
                             "1 0 0",
                             "0 1 0",
                             "0 0 1",
                             "$EndNodes",
                             "$Elements",
                             "2 2 1 2",
                             "2 1 2 1",
                             "1 1 2 3",
                             "3 1 4 1",
                             "2 1 2 3 4",
                             "$EndElements"};

// The tetrahedron file with line `line` (from 1) replaced by `text`
// (removed when `text` is null), and `extra` appended.
std::string tet_file(int line = 0, const char* text = "", const std::string& extra = "") {
  std::string out;
  int n = 0;
  for (const char* l : k_tet_lines) {
    ++n;
    if (n == line && !text)
      continue;
    out += (n == line ? text : l) + std::string("\n");
  }
  return out + extra;
}

TEST(GmshFile, ReadsTheMinimalTetrahedron) {
  const GeneratedGrid g = parse_gmsh(tet_file(), "tet.msh", "rest", "tet");
  ASSERT_EQ(g.topology.patches.size(), 2u);
  EXPECT_EQ(g.topology.patches[0].name, "physical_5");
  EXPECT_EQ(g.topology.patches[0].n_faces, 1);
  EXPECT_EQ(g.topology.patches[1].name, "rest");
  EXPECT_EQ(g.topology.patches[1].n_faces, 3);
}

TEST(GmshFile, MalformedFilesNameFileAndLine) {
  struct Case {
    std::string text;
    std::vector<const char*> needles;
  };
  std::string without_nodes, without_elements;
  for (int n = 1; n <= 27; ++n) {
    const std::string l = k_tet_lines[n - 1] + std::string("\n");
    if (n < 9 || n > 20)
      without_nodes += l;
    if (n < 21)
      without_elements += l;
  }
  std::string truncated;
  for (int n = 1; n <= 24; ++n)
    truncated += k_tet_lines[n - 1] + std::string("\n");
  const std::vector<Case> cases = {
      {"", {"bad.msh: empty file"}},
      {tet_file(2, "2.2 0 8"), {"bad.msh:2: $MeshFormat: MSH version 2.2 is not supported"}},
      {tet_file(2, "4.1 1 8"), {"bad.msh:2:", "binary MSH is not supported"}},
      {tet_file(1, nullptr), {"bad.msh:1: expected a section header", "'4.1 0 8'"}},
      {tet_file(6, "1 0 0 0 1 1 0 1 5"),
       {"bad.msh:6: $Entities: surface 1: the line ends before its number of bounding entities"}},
      {tet_file(10, "1 100000000 1 4"), {"bad.msh:10: $Nodes: announces 100000000 nodes"}},
      {tet_file(11, "3 1 0 3"), {"bad.msh:15: $Nodes: expected x y z of node 1 (3 values), got 1"}},
      {tet_file(13, "1"), {"bad.msh:13: $Nodes: node tag 1 listed twice"}},
      {tet_file(17, "1 0 zz"), {"bad.msh:17:", "coordinate of node 2", "got 'zz'"}},
      {tet_file(25, "3 1 99 1"), {"bad.msh:25: $Elements: unknown element type 99 in a 3-D block"}},
      {tet_file(25, "3 1 11 1"),
       {"bad.msh:25:", "element type 11 (second-order tetrahedron) is not supported",
        "first-order"}},
      {tet_file(26, "2 1 2 3"),
       {"bad.msh:26: $Elements: expected the element tag and 4 node tags"}},
      {tet_file(26, "2 1 2 3 9"),
       {"bad.msh:26: $Elements: tetrahedron 2: node 9 is not in $Nodes"}},
      {tet_file(26, "1 1 2 3 4"), {"bad.msh:26: $Elements: element tag 1 listed twice"}},
      {tet_file(24, "1 1 1 2"), {"bad.msh:24:", "triangle 1 lists a node twice"}},
      {tet_file(19, "0 0 0"), {"bad.msh:26:", "tetrahedron 2 has zero volume"}},
      {tet_file(22, "2 3 1 2"), {"bad.msh:26: $Elements: the element blocks hold 2 elements"}},
      {without_nodes, {"bad.msh:9: $Elements: $Elements before $Nodes"}},
      {without_elements, {"bad.msh: no $Elements section"}},
      {truncated, {"bad.msh:24: $Elements: end of file; expected element block 2 of 2"}},
      {tet_file(0, "", "$PartitionedEntities\n1\n$EndPartitionedEntities\n"),
       {"bad.msh:28: $PartitionedEntities: a partitioned mesh is not supported"}},
      {tet_file(0, "", "$Foo\n1\n"),
       {"bad.msh:29: $Foo: end of file; expected $EndFoo closing the section opened at line 28"}},
      {tet_file(0, "", "$EndNodes\n"), {"bad.msh:28:", "'$EndNodes' closes no open section"}},
      {tet_file(27, "$EndElement"), {"bad.msh:27: $Elements: expected $EndElements"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text.substr(0, 200));
    test::expect_input_error([&] { parse_gmsh(c.text, "bad.msh", "rest", "tet"); }, c.needles);
  }
}

TEST(GmshFile, WriterRefusesWhatMshCannotStore) {
  test::ScratchDirectory dir;
  GeneratedGrid g = parse_gmsh(tet_file(), "tet.msh", "rest", "tet");
  g.topology.patches[1].name = "a \"quoted\" name";
  test::expect_input_error([&] { write_gmsh(dir.path() / "x.msh", g.topology); },
                           {"write_gmsh", "has a double quote"});
  test::expect_input_error([&] { read_gmsh(dir.path() / "missing.msh", "rest", "tet"); },
                           {"cannot read grid file", "missing.msh"});
}

}  // namespace
}  // namespace oversea
