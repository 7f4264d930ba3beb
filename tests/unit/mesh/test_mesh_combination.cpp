// Joining meshes: cells, faces and patches of every part land where the
// documented order puts them, with geometry and connectivity intact.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mesh/MeshCombination.hpp"
#include "mesh/MeshGeometry.hpp"
#include "support/HexBox.hpp"

namespace oversea {
namespace {

TEST(MeshCombination, PartsKeepTheirCellsFacesPatchesAndGeometry) {
  const MeshTopology a =
      test::hex_box(test::linspace(0, 1, 3), test::linspace(0, 1, 2), test::linspace(0, 1, 1));
  const MeshTopology b =
      test::hex_box(test::linspace(5, 6, 2), test::linspace(0, 2, 2), test::linspace(0, 1, 2));
  const MeshGeometry ga = compute_geometry(a), gb = compute_geometry(b);
  const CombinedMesh m = combine_meshes({{&a, &ga, &a.points, "a"}, {&b, &gb, &b.points, "b"}});
  const MeshTopology& t = m.topology;
  ASSERT_EQ(t.n_cells(), a.n_cells() + b.n_cells());
  EXPECT_EQ(t.n_owned_cells, t.n_cells());
  EXPECT_EQ(t.n_internal_faces(), a.n_internal_faces() + b.n_internal_faces());
  EXPECT_EQ(t.n_faces(), a.n_faces() + b.n_faces());
  EXPECT_EQ(t.n_points(), a.n_points() + b.n_points());
  EXPECT_EQ(m.cell_offset, (std::vector<Index>{0, a.n_cells(), a.n_cells() + b.n_cells()}));
  ASSERT_EQ(t.patches.size(), a.patches.size() + b.patches.size());
  EXPECT_EQ(t.patches.front().name, "a/" + a.patches.front().name);
  EXPECT_EQ(t.patches[a.patches.size()].name, "b/" + b.patches.front().name);
  // Boundary faces are grouped patch by patch after every internal face.
  Index expected_first = t.n_internal_faces();
  for (const Patch& p : t.patches) {
    EXPECT_EQ(p.first_face, expected_first) << p.name;
    expected_first += p.n_faces;
  }
  EXPECT_EQ(expected_first, t.n_faces());
  // No face joins the parts, and recomputed geometry equals the carried one.
  for (Index f = 0; f < t.n_internal_faces(); ++f) {
    EXPECT_EQ(t.owner[f] < a.n_cells(), t.neighbour[f] < a.n_cells()) << f;
  }
  const MeshGeometry again = compute_geometry(t);
  for (Index c = 0; c < t.n_cells(); ++c) {
    EXPECT_NEAR((again.cell_centre[c] - m.geometry.cell_centre[c]).norm(), 0.0, 1e-12);
    EXPECT_NEAR(again.cell_volume[c], m.geometry.cell_volume[c], 1e-12);
  }
  for (Index f = 0; f < t.n_faces(); ++f)
    EXPECT_NEAR((again.face_area[f] - m.geometry.face_area[f]).norm(), 0.0, 1e-12) << f;
}

TEST(MeshCombination, PointsReplaceThePartsOwn) {
  const MeshTopology a =
      test::hex_box(test::linspace(0, 1, 1), test::linspace(0, 1, 1), test::linspace(0, 1, 1));
  std::vector<Vec3> moved = a.points;
  for (Vec3& p : moved)
    p += Vec3(10, 0, 0);
  const MeshGeometry ga = compute_geometry(a);
  const CombinedMesh m = combine_meshes({{&a, &ga, &moved, "a"}});
  EXPECT_DOUBLE_EQ(m.topology.points.front().x(), moved.front().x());
  const std::vector<Vec3> too_few(3);
  EXPECT_THROW(combine_meshes({{&a, &ga, &too_few, "a"}}), std::invalid_argument);
}

}  // namespace
}  // namespace oversea
