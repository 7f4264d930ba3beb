// Wall distance from the gathered wall faces: exact for cell centres over
// plane walls, the nearest of several walls.
#include <gtest/gtest.h>

#include "core/Communicator.hpp"
#include "core/Error.hpp"
#include "fv/FvGeometry.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/Partition.hpp"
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

}  // namespace
}  // namespace oversea
