// Wall distance from the gathered wall faces: exact for cell centres over
// plane walls, the nearest of several walls; on grids that move, the same
// as a fresh computation where the cells and walls now are.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Communicator.hpp"
#include "core/Error.hpp"
#include "fv/FvGeometry.hpp"
#include "mesh/MeshCombination.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/Partition.hpp"
#include "mesh/RigidTransform.hpp"
#include "support/HexBox.hpp"
#include "turbulence/WallDistance.hpp"

namespace oversea {
namespace {

LocalMesh box(int n) {
  const MeshTopology t =
      test::hex_box(test::linspace(0, 1, n), test::linspace(0, 2, n), test::linspace(0, 0.5, 2));
  return extract_local_mesh(t, compute_geometry(t), std::vector<int>(t.n_cells(), 0), 0);
}

TEST(WallDistance, IsTheDistanceToTheNearestWallFace) {
  const LocalMesh mesh = box(8);
  const FvGeometry g = make_fv_geometry(mesh);
  const Communicator comm;
  const Index y_min = mesh.topology.find_patch("y_min"), x_max = mesh.topology.find_patch("x_max");
  const std::vector<Real> one =
      wall_distance(mesh.topology, mesh.topology.points, g, {y_min}, comm);
  const std::vector<Real> two =
      wall_distance(mesh.topology, mesh.topology.points, g, {y_min, x_max}, comm);
  for (Index c = 0; c < g.n_cells; ++c) {
    const Vec3& x = g.cell_centre[c];
    EXPECT_NEAR(one[c], x.y(), 1e-12) << "cell " << c;
    EXPECT_NEAR(two[c], std::min(x.y(), 1.0 - x.x()), 1e-12) << "cell " << c;
  }
}

TEST(WallDistance, WithoutWallsIsAnError) {
  const LocalMesh mesh = box(3);
  const FvGeometry g = make_fv_geometry(mesh);
  EXPECT_THROW(wall_distance(mesh.topology, mesh.topology.points, g, {}, Communicator()),
               InputError);
}

// A background box (zone 0, its y_min side a wall: a seabed) and a square
// "body" block over it (zone 1, its four sides walls), joined as an overset
// case joins its grids.
struct TwoZones {
  CombinedMesh mesh;
  std::vector<Index> walls;
  std::vector<std::int32_t> point_zone;

  TwoZones() {
    const MeshTopology background =
        test::hex_box(test::linspace(-2, 2, 16), test::linspace(-2, 2, 16), {0.0, 0.2});
    const MeshTopology body =
        test::hex_box(test::linspace(-0.5, 0.5, 5), test::linspace(-0.5, 0.5, 5), {0.0, 0.2});
    const MeshGeometry gb = compute_geometry(background), gs = compute_geometry(body);
    mesh = combine_meshes(
        {{&background, &gb, &background.points, "background"}, {&body, &gs, &body.points, "body"}});
    for (const char* name :
         {"background/y_min", "body/x_min", "body/x_max", "body/y_min", "body/y_max"})
      walls.push_back(mesh.topology.find_patch(name));
    point_zone.assign(static_cast<std::size_t>(mesh.topology.n_points()), 0);
    for (Index f = 0; f < mesh.topology.n_faces(); ++f) {
      if (mesh.topology.owner[f] < mesh.cell_offset[1])
        continue;
      for (Index k = mesh.topology.face_vertex_offsets[f];
           k < mesh.topology.face_vertex_offsets[f + 1]; ++k)
        point_zone[mesh.topology.face_vertices[k]] = 1;
    }
  }
  // The whole mesh as one rank's part, its points moved zone by zone.
  LocalMesh placed(const std::vector<RigidTransform>& d) const {
    MeshTopology t = mesh.topology;
    for (std::size_t p = 0; p < t.points.size(); ++p)
      t.points[p] = d[point_zone[p]].apply_to_point(t.points[p]);
    return extract_local_mesh(t, compute_geometry(t), std::vector<int>(t.n_cells(), 0), 0);
  }
  std::vector<std::int32_t> zones(const LocalMesh& local) const {
    std::vector<std::int32_t> z;
    for (const GlobalIndex id : local.topology.cell_global_ids)
      z.push_back(id < mesh.cell_offset[1] ? 0 : 1);
    return z;
  }
};

TEST(MovingWallDistance, IsAFreshComputationWhereTheGridsMoved) {
  const TwoZones two;
  const Communicator comm;
  const std::vector<RigidTransform> start(2);
  const LocalMesh at_start = two.placed(start);
  const FvGeometry g0 = make_fv_geometry(at_start);
  const MovingWallDistance walls(at_start.topology, at_start.topology.points, g0.cell_centre,
                                 two.zones(at_start), 2, two.walls, comm);
  EXPECT_EQ(walls.initial(),
            wall_distance(at_start.topology, at_start.topology.points, g0, two.walls, comm));

  // The body turned by 30 degrees and carried 0.7 m along x, 0.3 m along y;
  // the background stays.
  std::vector<RigidTransform> moved(2);
  moved[1] = RigidTransform::from_euler(std::numbers::pi / 6, 0, 0, Vec3(0.7, 0.3, 0.0));
  const LocalMesh there = two.placed(moved);
  const FvGeometry g1 = make_fv_geometry(there);
  const std::vector<Real> fresh =
      wall_distance(there.topology, there.topology.points, g1, two.walls, comm);
  const std::vector<Real> d = walls.distance(g1.cell_centre, moved);
  const std::vector<Real> before = walls.initial();
  ASSERT_EQ(d.size(), fresh.size());
  Real largest_change = 0;
  for (std::size_t c = 0; c < d.size(); ++c) {
    EXPECT_NEAR(d[c], fresh[c], 1e-12) << "cell " << c;
    largest_change = std::max(largest_change, std::abs(d[c] - before[c]));
  }
  // The motion does change the distances (the test can tell).
  EXPECT_GT(largest_change, 0.5);
  // The background's cells are measured against the moved body, the body's
  // against the seabed; each against its own walls keeps its t = 0 value.
  EXPECT_EQ(walls.last_searches(), static_cast<std::int64_t>(d.size()));
  // A body cell's distance to its own walls did not change: the cell at
  // the block's centre is 0.5 m from all four sides.
  int centres = 0;
  for (Index c = 0; c < g1.n_cells; ++c) {
    if ((g1.cell_centre[c] - Vec3(0.7, 0.3, 0.1)).norm() < 1e-9) {
      EXPECT_NEAR(d[c], 0.5, 1e-12);
      ++centres;
    }
  }
  EXPECT_EQ(centres, 1);
  // Nothing moved: every cell keeps its t = 0 distance, with no search.
  EXPECT_EQ(walls.distance(g0.cell_centre, start), before);
  EXPECT_EQ(walls.last_searches(), 0);
  // Both moved as one body: the same, seabed and all.
  const std::vector<RigidTransform> both(2, moved[1]);
  EXPECT_EQ(walls.distance(make_fv_geometry(two.placed(both)).cell_centre, both), before);
  EXPECT_EQ(walls.last_searches(), 0);
  // The background moved instead and the body stayed where it was.
  const std::vector<RigidTransform> back{moved[1], start[0]};
  const LocalMesh swapped = two.placed(back);
  const FvGeometry g2 = make_fv_geometry(swapped);
  const std::vector<Real> fresh2 =
      wall_distance(swapped.topology, swapped.topology.points, g2, two.walls, comm);
  const std::vector<Real> d2 = walls.distance(g2.cell_centre, back);
  for (std::size_t c = 0; c < d2.size(); ++c)
    EXPECT_NEAR(d2[c], fresh2[c], 1e-12) << "cell " << c;
}

TEST(MovingWallDistance, WithoutWallsIsAnError) {
  const TwoZones two;
  const LocalMesh local = two.placed(std::vector<RigidTransform>(2));
  const FvGeometry g = make_fv_geometry(local);
  EXPECT_THROW(MovingWallDistance(local.topology, local.topology.points, g.cell_centre,
                                  two.zones(local), 2, {}, Communicator()),
               InputError);
}

}  // namespace
}  // namespace oversea
