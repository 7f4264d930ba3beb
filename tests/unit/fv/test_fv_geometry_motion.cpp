// Moving one component grid of a composite mesh rigidly gives the geometry
// of the mesh built in the moved position, and leaves the other grid alone.
#include <gtest/gtest.h>

#include "fv/FvGeometry.hpp"
#include "mesh/MeshCombination.hpp"
#include "mesh/MeshGeometry.hpp"
#include "support/HexBox.hpp"

namespace oversea {
namespace {

// Background box and a sheared patch box, the patch placed by `patch_pose`,
// joined into one mesh on one rank.
struct Composite {
  LocalMesh local;
  std::vector<std::int32_t> zone;
};

Composite composite(const RigidTransform& patch_pose) {
  const MeshTopology background =
      test::hex_box(test::linspace(0, 2, 4), test::linspace(0, 2, 4), test::linspace(0, 1, 2));
  const MeshTopology patch = test::hex_box(
      test::linspace(-0.3, 0.3, 3), test::linspace(-0.3, 0.3, 3), test::linspace(0, 0.4, 2),
      [](const Vec3& x, int, int, int) { return Vec3(x.x() + 0.2 * x.y() * x.y(), x.y(), x.z()); });
  const MeshGeometry gb = compute_geometry(background);
  const MeshGeometry gp = transform_geometry(compute_geometry(patch), patch_pose);
  const std::vector<Vec3> pp = transform_points(patch.points, patch_pose);
  const CombinedMesh joined =
      combine_meshes({{&background, &gb, &background.points, "bg"}, {&patch, &gp, &pp, "patch"}});
  Composite c;
  const std::vector<int> ranks(static_cast<std::size_t>(joined.topology.n_cells()), 0);
  c.local = extract_local_mesh(joined.topology, joined.geometry, ranks, 0);
  for (Index i = 0; i < joined.topology.n_cells(); ++i)
    c.zone.push_back(i < joined.cell_offset[1] ? 0 : 1);
  return c;
}

void expect_near(const Vec3& a, const Vec3& b, const char* what, Index i) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-13) << what << " " << i;
}

TEST(FvGeometryMotion, MovedZoneEqualsTheGeometryBuiltThere) {
  const RigidTransform start = RigidTransform::from_euler(0.3, 0.0, 0.0, Vec3(1.0, 1.0, 0.3));
  const RigidTransform step = RigidTransform::from_euler(0.2, 0.1, -0.15, Vec3(0.05, -0.1, 0.02));
  const Composite before = composite(start);
  const Composite after = composite(step * start);
  FvGeometry moved = make_fv_geometry(before.local);
  move_zone_rigidly(moved, before.zone, 1, step);
  const FvGeometry built = make_fv_geometry(after.local);
  ASSERT_EQ(moved.n_faces, built.n_faces);
  for (Index c = 0; c < moved.n_cells; ++c) {
    expect_near(moved.cell_centre[c], built.cell_centre[c], "cell centre", c);
    EXPECT_NEAR(moved.volume[c], built.volume[c], 1e-15) << c;
  }
  for (Index f = 0; f < moved.n_faces; ++f) {
    expect_near(moved.area[f], built.area[f], "area", f);
    expect_near(moved.face_centre[f], built.face_centre[f], "face centre", f);
    expect_near(moved.delta[f], built.delta[f], "delta", f);
    expect_near(moved.non_orthogonal[f], built.non_orthogonal[f], "non-orthogonal part", f);
    EXPECT_NEAR(moved.weight[f], built.weight[f], 1e-13) << f;
    EXPECT_NEAR(moved.diffusion_coefficient[f], built.diffusion_coefficient[f],
                1e-12 * built.diffusion_coefficient[f])
        << f;
    if (f >= moved.n_internal_faces) {
      const Index b = moved.boundary_index(f);
      EXPECT_EQ(moved.wall_second_cell(b), built.wall_second_cell(b)) << f;
      EXPECT_NEAR(moved.wall_second_position[b], built.wall_second_position[b], 1e-12) << f;
    }
  }
  // The background did not move at all (bitwise).
  const FvGeometry still = make_fv_geometry(before.local);
  for (Index f = 0; f < moved.n_faces; ++f) {
    if (before.zone[moved.owner[f]] == 0) {
      EXPECT_EQ(moved.area[f], still.area[f]);
      EXPECT_EQ(moved.face_centre[f], still.face_centre[f]);
    }
  }
}

TEST(FvGeometryMotion, ZoneListOfAnotherSizeIsRefused) {
  const Composite c = composite(RigidTransform{});
  FvGeometry g = make_fv_geometry(c.local);
  EXPECT_THROW(move_zone_rigidly(g, {0, 1}, 1, RigidTransform{}), std::invalid_argument);
}

}  // namespace
}  // namespace oversea
