// Swept volumes of moving faces: exact for translation, signed along the
// area vector, and summing over each cell to its volume change, so that a
// rigidly moving grid satisfies the geometric conservation law exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/MeshGeometry.hpp"
#include "mesh/RigidTransform.hpp"
#include "mesh/SweptVolume.hpp"
#include "support/HexBox.hpp"

namespace oversea {
namespace {

std::vector<Vec3> moved(const std::vector<Vec3>& loop, const Vec3& by) {
  std::vector<Vec3> out = loop;
  for (Vec3& p : out)
    p += by;
  return out;
}

TEST(SweptVolume, TranslationSweepsAreaTimesNormalDistance) {
  // Unit square in z = 0, counter-clockwise seen from +z: area vector +z.
  const std::vector<Vec3> square = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(face_swept_volume(square, moved(square, {0, 0, 0.3})), 0.6, 1e-15);
  EXPECT_NEAR(face_swept_volume(square, moved(square, {0, 0, -0.3})), -0.6, 1e-15);
  EXPECT_NEAR(face_swept_volume(square, moved(square, {5, -2, 0.1})), 0.2, 1e-15);
  EXPECT_NEAR(face_swept_volume(square, moved(square, {1, 1, 0})), 0.0, 1e-15);
  const std::vector<Vec3> triangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_NEAR(face_swept_volume(triangle, moved(triangle, {0.2, 0.4, 1.0})), 0.5, 1e-15);
}

TEST(SweptVolume, SpinningInItsOwnPlaneSweepsNothing) {
  const std::vector<Vec3> square = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const RigidTransform spin = RigidTransform::from_euler(0.7, 0.0, 0.0, Vec3::Zero());  // about z
  std::vector<Vec3> turned;
  for (const Vec3& p : square)
    turned.push_back(spin.apply_to_point(p));
  EXPECT_NEAR(face_swept_volume(square, turned), 0.0, 1e-15);
}

TEST(SweptVolume, ShearedPrismIsBaseTimesHeight) {
  // The top of a prism moved obliquely: volume = area × normal height.
  const std::vector<Vec3> pentagon = {
      {0, 0, 0}, {1, 0, 0}, {1.5, 0.8, 0}, {0.5, 1.4, 0}, {-0.4, 0.7, 0}};
  Vec3 area, centre;
  polygon_area_centre(pentagon, area, centre);
  EXPECT_NEAR(face_swept_volume(pentagon, moved(pentagon, {0.9, -0.3, 0.25})), area.z() * 0.25,
              1e-14);
}

// A 4×3×2 block whose interior and boundary nodes are jittered, so its faces
// are not planar.
MeshTopology jittered_block() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> jitter(-0.08, 0.08);
  return test::hex_box(test::linspace(0, 1, 4), test::linspace(0, 0.75, 3),
                       test::linspace(0, 0.5, 2), [&](const Vec3& x, int, int, int) {
                         return Vec3(x + Vec3(jitter(rng), jitter(rng), jitter(rng)));
                       });
}

// Σ over each cell's faces of the outward swept volume.
std::vector<Real> cell_sums(const MeshTopology& t, const std::vector<Real>& swept) {
  std::vector<Real> sum(static_cast<std::size_t>(t.n_cells()), 0.0);
  for (Index f = 0; f < t.n_faces(); ++f) {
    sum[t.owner[f]] += swept[f];
    if (f < t.n_internal_faces())
      sum[t.neighbour[f]] -= swept[f];
  }
  return sum;
}

TEST(SweptVolume, RigidMotionOfEveryCellSweepsNoNetVolume) {
  const MeshTopology t = jittered_block();
  const RigidTransform motion = RigidTransform::from_euler(0.4, -0.25, 0.6, Vec3(0.3, -1.2, 0.7));
  const std::vector<Vec3> after = transform_points(t.points, motion);
  const std::vector<Real> swept = swept_volumes(t, t.points, after);
  const MeshGeometry g = compute_geometry(t);
  Real largest_face = 0;
  for (Index f = 0; f < t.n_faces(); ++f)
    largest_face = std::max(largest_face, std::abs(swept[f]));
  EXPECT_GT(largest_face, 0.01);  // the faces did sweep volume
  const std::vector<Real> sum = cell_sums(t, swept);
  for (Index c = 0; c < t.n_cells(); ++c)
    EXPECT_NEAR(sum[c], 0.0, 1e-15 * 100) << "cell " << c << " of volume " << g.cell_volume[c];
}

TEST(SweptVolume, DeformationSweepsTheVolumeChange) {
  // An affine stretch keeps faces planar, so the triangulated cells are the
  // cells MeshGeometry measures: the swept volumes close on its volumes.
  const MeshTopology before = test::hex_box(
      test::linspace(0, 1, 3), test::linspace(0, 1, 2), test::linspace(0, 1, 2),
      [](const Vec3& x, int, int, int) { return Vec3(x.x() + 0.3 * x.y(), x.y(), x.z()); });
  MeshTopology after = before;
  for (Vec3& p : after.points)
    p = Vec3(1.2 * p.x() + 0.1 * p.z(), 0.9 * p.y(), 1.05 * p.z() + 0.2 * p.x());
  const std::vector<Real> sum =
      cell_sums(before, swept_volumes(before, before.points, after.points));
  const MeshGeometry g0 = compute_geometry(before), g1 = compute_geometry(after);
  for (Index c = 0; c < before.n_cells(); ++c) {
    EXPECT_GT(std::abs(g1.cell_volume[c] - g0.cell_volume[c]), 1e-3);
    EXPECT_NEAR(sum[c], g1.cell_volume[c] - g0.cell_volume[c], 1e-15 * 100) << "cell " << c;
  }
}

TEST(SweptVolume, MismatchedInputIsRefused) {
  const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Vec3> three(square.begin(), square.begin() + 3);
  EXPECT_THROW(face_swept_volume(square, three), std::invalid_argument);
  const std::vector<Vec3> two(square.begin(), square.begin() + 2);
  EXPECT_THROW(face_swept_volume(two, two), std::invalid_argument);
  const MeshTopology t = jittered_block();
  EXPECT_THROW(swept_volumes(t, t.points, three), std::invalid_argument);
}

}  // namespace
}  // namespace oversea
