#include <gtest/gtest.h>

#include <numbers>

#include "mesh/MeshBuilder.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {
namespace {

TEST(RigidTransform, EulerAnglesFollowYawPitchRollOrder) {
  const Real d = std::numbers::pi / 180.0;
  // Pure yaw of 90°: body x (forward) points East (inertial y).
  auto yaw = RigidTransform::from_euler(90 * d, 0, 0, Vec3::Zero());
  EXPECT_LT((yaw.apply_to_vector(Vec3::UnitX()) - Vec3::UnitY()).norm(), 1e-15);
  // Pitch up by 90° (z down): the nose (body x) points up, i.e. to −z0.
  auto pitch = RigidTransform::from_euler(0, 90 * d, 0, Vec3::Zero());
  EXPECT_LT((pitch.apply_to_vector(Vec3::UnitX()) + Vec3::UnitZ()).norm(), 1e-15);
  // Roll is applied first (innermost), yaw last.
  auto both = RigidTransform::from_euler(90 * d, 0, 90 * d, Vec3::Zero());
  EXPECT_LT((both.apply_to_vector(Vec3::UnitY()) - Vec3::UnitZ()).norm(), 1e-15);
}

TEST(RigidTransform, InverseAndCompositionRoundTrip) {
  auto a = RigidTransform::from_euler(0.3, -0.2, 0.7, Vec3(1, 2, 3));
  auto b = RigidTransform::from_euler(-1.1, 0.4, 0.1, Vec3(-4, 0.5, 2));
  const Vec3 x(0.7, -0.3, 1.9);
  EXPECT_LT(((a * b).apply_to_point(x) - a.apply_to_point(b.apply_to_point(x))).norm(), 1e-14);
  EXPECT_LT((a.inverse().apply_to_point(a.apply_to_point(x)) - x).norm(), 1e-14);
}

TEST(RigidTransform, TransformedGeometryEqualsGeometryOfTransformedPoints) {
  // A sheared two-cell block: geometry moved by the transform must equal the
  // geometry recomputed from moved points, without regenerating connectivity.
  MeshBuilder b;
  std::vector<Index> v;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        v.push_back(b.add_point({i + 0.3 * k, j + 0.1 * i, k * 1.5 + 0.2 * j}));
  b.add_cell(CellShape::hexahedron,
             std::vector<Index>{v[0], v[1], v[3], v[2], v[4], v[5], v[7], v[6]});
  const std::vector<Index> cell = {v[0], v[1], v[3], v[2], v[4], v[5], v[7], v[6]};
  for (const auto& lf : local_faces(CellShape::hexahedron)) {
    std::vector<Index> loop;
    for (int q : lf)
      loop.push_back(cell[q]);
    b.add_boundary_face(loop, "all");
  }
  MeshTopology t = b.build("moved");
  const MeshGeometry reference = compute_geometry(t);
  const auto xf = RigidTransform::from_euler(0.5, -0.3, 1.2, Vec3(10, -3, 7));
  const MeshGeometry moved = transform_geometry(reference, xf);
  t.points = transform_points(t.points, xf);
  const MeshGeometry recomputed = compute_geometry(t);
  EXPECT_NEAR(moved.cell_volume[0], recomputed.cell_volume[0], 1e-13);
  EXPECT_LT((moved.cell_centre[0] - recomputed.cell_centre[0]).norm(), 1e-13);
  for (Index f = 0; f < t.n_faces(); ++f) {
    EXPECT_LT((moved.face_area[f] - recomputed.face_area[f]).norm(), 1e-13);
    EXPECT_LT((moved.face_centre[f] - recomputed.face_centre[f]).norm(), 1e-13);
  }
}

}  // namespace
}  // namespace oversea
