// Second volume moments by the divergence theorem (VolumeMoments,
// SurfaceMesh::enclosed_inertia) against analytic solids: a cube, a box
// moved and turned (parallel-axis terms and products of inertia), and a
// triangulated ellipsoid converging at second order to the smooth one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/SurfaceMesh.hpp"
#include "mesh/VolumeMoments.hpp"
#include "support/TestSolids.hpp"

namespace oversea {
namespace {

using test::box_surface;

// Ellipsoid with 2 n_lat points around each of its rings.
SurfaceMesh ellipsoid(const Vec3& semi_axes, int n_lat) {
  return test::ellipsoid_surface(semi_axes, n_lat, 2 * n_lat);
}

Mat3 box_inertia(const Vec3& l) {
  const Real v = l.prod();
  return Vec3(v * (l.y() * l.y() + l.z() * l.z()) / 12, v * (l.x() * l.x() + l.z() * l.z()) / 12,
              v * (l.x() * l.x() + l.y() * l.y()) / 12)
      .asDiagonal();
}

TEST(VolumeMoments, UnitCube) {
  const SurfaceMesh s = box_surface(Vec3(1, 1, 1));
  ASSERT_TRUE(s.is_closed_and_oriented());
  const VolumeMoments m = s.enclosed_moments();
  EXPECT_NEAR(m.volume(), 1.0, 1e-15);
  EXPECT_NEAR((m.centroid() - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-15);
  // I = V (a² + b²) / 12 = 1/6 about every axis, no products.
  EXPECT_NEAR((s.enclosed_inertia() - Mat3::Identity() / 6).cwiseAbs().maxCoeff(), 0.0, 1e-15);
}

TEST(VolumeMoments, BoxMovedAndTurnedHasTheRotatedTensorAboutItsCentroid) {
  // A 2 × 3 × 5 box turned about a skew axis and moved far from the origin:
  // the tensor about its centroid is R J Rᵀ, with products of inertia, and
  // nothing of the parallel-axis term about the origin may remain.
  const Vec3 size(2, 3, 5);
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 t(40, -25, 10);
  const SurfaceMesh s = box_surface(size, r, t);
  const VolumeMoments m = s.enclosed_moments();
  EXPECT_NEAR(m.volume(), 30.0, 1e-12);
  EXPECT_NEAR((m.centroid() - (t + r * size / 2)).norm(), 0.0, 1e-12);
  const Mat3 expected = r * box_inertia(size) * r.transpose();
  EXPECT_GT(std::abs(expected(0, 1)), 1.0);  // the test has products of inertia
  EXPECT_NEAR((s.enclosed_inertia() - expected).cwiseAbs().maxCoeff(), 0.0, 1e-11);
}

TEST(VolumeMoments, AddsClosedSolidsAboutDifferentReferencePoints) {
  // Two boxes, each accumulated about its own far point, then added: the
  // moments of both about one point (parallel-axis shifts in add()).
  const Vec3 la(2, 3, 5), lb(1, 1, 4), ta(1, 1, 1), tb(-6, 2, 0);
  const SurfaceMesh a = box_surface(la, Mat3::Identity(), ta),
                    b = box_surface(lb, Mat3::Identity(), tb);
  VolumeMoments both(Vec3(7, 0, 0)), mb(Vec3(0, -3, 2));
  for (const auto& t : a.triangles)
    both.add_triangle(a.points[t[0]], a.points[t[1]], a.points[t[2]]);
  for (const auto& t : b.triangles)
    mb.add_triangle(b.points[t[0]], b.points[t[1]], b.points[t[2]]);
  both.add(mb);
  const Real va = la.prod(), vb = lb.prod();
  const Vec3 ca = ta + la / 2, cb = tb + lb / 2, c = (va * ca + vb * cb) / (va + vb);
  const auto shifted = [&](const Mat3& j, Real v, const Vec3& d) {
    return Mat3(j + v * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  const Mat3 expected = shifted(box_inertia(la), va, ca - c) + shifted(box_inertia(lb), vb, cb - c);
  EXPECT_NEAR(both.volume(), va + vb, 1e-12);
  EXPECT_NEAR((both.centroid() - c).norm(), 0.0, 1e-12);
  EXPECT_NEAR((both.inertia_about_centroid() - expected).cwiseAbs().maxCoeff(), 0.0, 1e-11);
}

TEST(VolumeMoments, TriangulatedEllipsoidConvergesAtSecondOrder) {
  // Smooth ellipsoid: V = 4/3 π a b c, Ixx = V (b² + c²) / 5, ... The
  // inscribed polyhedron misses O(h²) of the volume, so the errors of the
  // volume and of each moment fall by 4 when the rings double.
  const Vec3 axes(3.0, 1.0, 0.5);
  const Real v = 4.0 / 3.0 * std::numbers::pi * axes.prod();
  const Vec3 sq = axes.cwiseProduct(axes);
  const Vec3 exact(v * (sq.y() + sq.z()) / 5, v * (sq.x() + sq.z()) / 5, v * (sq.x() + sq.y()) / 5);
  std::vector<Real> volume_error, inertia_error;
  for (const int n : {16, 32, 64, 128}) {
    const SurfaceMesh s = ellipsoid(axes, n);
    ASSERT_TRUE(s.is_closed_and_oriented());
    const VolumeMoments m = s.enclosed_moments();
    const Mat3 j = m.inertia_about_centroid();
    EXPECT_NEAR(m.centroid().norm(), 0.0, 1e-12);
    EXPECT_NEAR((j - Mat3(j.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    volume_error.push_back(std::abs(m.volume() / v - 1));
    inertia_error.push_back(
        (j.diagonal().cwiseQuotient(exact) - Vec3::Ones()).cwiseAbs().maxCoeff());
  }
  for (std::size_t k = 1; k < volume_error.size(); ++k) {
    EXPECT_NEAR(std::log2(volume_error[k - 1] / volume_error[k]), 2.0, 0.1) << k;
    EXPECT_NEAR(std::log2(inertia_error[k - 1] / inertia_error[k]), 2.0, 0.1) << k;
  }
  // 128 rings (32 512 triangles): measured 0.0251 % of the volume and
  // 0.0452 % of the largest moment error.
  EXPECT_LT(volume_error.back(), 2.6e-4);
  EXPECT_LT(inertia_error.back(), 4.6e-4);
}

}  // namespace
}  // namespace oversea
