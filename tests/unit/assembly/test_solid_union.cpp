// Volume moments of a union of closed surfaces (a hull with a sail and fins
// whose roots lie inside it) against inclusion–exclusion of boxes, turned and
// moved so that no intersection is axis-aligned, and against the analytic
// union of two overlapping spheres.
#include "assembly/SolidUnion.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/Error.hpp"
#include "support/TestSolids.hpp"

namespace oversea {
namespace {

using test::box_surface;

// Moments about the origin of boxes [lo, hi], added or subtracted.
struct BoxMoments {
  Real volume = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();

  void add(const Vec3& lo, const Vec3& hi, Real sign = 1) {
    const Vec3 l = hi - lo, c = (lo + hi) / 2;
    const Real v = sign * l.prod();
    volume += v;
    first += v * c;
    second += v * (c * c.transpose() + Mat3((l.cwiseProduct(l) / 12).asDiagonal()));
  }
  Vec3 centroid() const { return first / volume; }
  Mat3 inertia_about_centroid() const {
    const Mat3 s = second - volume * centroid() * centroid().transpose();
    return s.trace() * Mat3::Identity() - s;
  }
};

SurfaceMesh placed_box(const std::string& name, const Vec3& lo, const Vec3& hi, const Mat3& r,
                       const Vec3& t) {
  SurfaceMesh s = box_surface(hi - lo, r, r * lo + t);
  s.name = name;
  return s;
}

void expect_moments(const VolumeMoments& m, const BoxMoments& e, const Mat3& r, const Vec3& t,
                    Real tolerance) {
  const Real scale = e.inertia_about_centroid().cwiseAbs().maxCoeff();
  EXPECT_NEAR(m.volume(), e.volume, tolerance * e.volume);
  EXPECT_NEAR((m.centroid() - (r * e.centroid() + t)).norm(), 0.0, tolerance * std::cbrt(e.volume));
  EXPECT_NEAR((m.inertia_about_centroid() - r * e.inertia_about_centroid() * r.transpose())
                  .cwiseAbs()
                  .maxCoeff(),
              0.0, tolerance * scale);
}

class SolidUnionOfBoxes : public ::testing::Test {
 protected:
  // Hull [0, 10] × [0, 2] × [0, 2]; a sail rising through its top, its root
  // 1 m inside; a fin plate through both its sides near the stern. No face
  // lies in another's plane.
  const Vec3 hull_lo{0, 0, 0}, hull_hi{10, 2, 2};
  const Vec3 sail_lo{4, 0.5, 1}, sail_hi{6, 1.5, 4};
  const Vec3 fin_lo{8.5, -1, 0.7}, fin_hi{9.2, 3, 1.3};
  const Mat3 r = Eigen::AngleAxisd(0.4, Vec3(0.3, -1, 2).normalized()).toRotationMatrix();
  const Vec3 t{120, -35, 8};
};

TEST_F(SolidUnionOfBoxes, HullSailAndFinsCountTheOverlapsOnce) {
  BoxMoments e;
  e.add(hull_lo, hull_hi);
  e.add(sail_lo, sail_hi);
  e.add(Vec3(4, 0.5, 1), Vec3(6, 1.5, 2), -1);  // sail ∩ hull
  e.add(fin_lo, fin_hi);
  e.add(Vec3(8.5, 0, 0.7), Vec3(9.2, 2, 1.3), -1);  // fin ∩ hull
  const std::vector<SurfaceMesh> parts{placed_box("hull", hull_lo, hull_hi, r, t),
                                       placed_box("sail", sail_lo, sail_hi, r, t),
                                       placed_box("fins", fin_lo, fin_hi, r, t)};
  const VolumeMoments m = union_moments(parts, t);
  // Corefinement cuts along the exact intersection: round-off only.
  expect_moments(m, e, r, t, 1e-12);
  // Not the plain sum: the roots' 2 m³ and 0.84 m³ are inside the hull.
  EXPECT_NEAR(m.volume(), 40 + 6 - 2 + 1.68 - 0.84, 1e-10);
}

TEST_F(SolidUnionOfBoxes, APartInsideAnotherAddsNothing) {
  BoxMoments e;
  e.add(hull_lo, hull_hi);
  const std::vector<SurfaceMesh> parts{
      placed_box("hull", hull_lo, hull_hi, r, t),
      placed_box("ballast", Vec3(2, 0.5, 0.5), Vec3(3, 1.5, 1.5), r, t)};
  expect_moments(union_moments(parts, t), e, r, t, 1e-12);
}

TEST_F(SolidUnionOfBoxes, DisjointPartsAddUp) {
  // Apart (boxes do not meet: added as they are), and with meeting bounding
  // boxes but disjoint solids (corefined, nothing cut).
  BoxMoments e;
  e.add(hull_lo, hull_hi);
  e.add(Vec3(20, 0, 0), Vec3(21, 1, 1));
  const std::vector<SurfaceMesh> apart{placed_box("hull", hull_lo, hull_hi, r, t),
                                       placed_box("buoy", Vec3(20, 0, 0), Vec3(21, 1, 1), r, t)};
  expect_moments(union_moments(apart, t), e, r, t, 1e-12);

  const SurfaceMesh ball = test::sphere_surface(1.0, 16, 32);
  const SurfaceMesh corner =
      box_surface(Vec3(0.7, 0.7, 0.7), Mat3::Identity(), Vec3(0.8, 0.8, 0.8));
  const VolumeMoments both = union_moments({ball, corner}, Vec3::Zero());
  EXPECT_NEAR(both.volume(), ball.enclosed_volume() + 0.343, 1e-12);
}

TEST(SolidUnion, TwoOverlappingSpheresLoseTheirLens) {
  // Unit spheres with centres d = 1 apart: V = 2·4π/3 − π(4 + d)(2 − d)²/12,
  // centroid midway. The inscribed triangulations (64 rings, 128 around)
  // fall short of the smooth spheres by the triangulation's error, which
  // the same spheres apart measure; the union adds no error of its own
  // beyond a fraction of it (the intersection circle's facets).
  const int n = 64;
  const SurfaceMesh a = test::sphere_surface(1.0, n, 2 * n, Vec3(0, 0, -0.5));
  const SurfaceMesh b = test::sphere_surface(1.0, n, 2 * n, Vec3(0, 0, 0.5));
  const Real pi = std::numbers::pi;
  const Real sphere = 4 * pi / 3, lens = pi * 5 / 12;
  const Real facet_error = 1 - a.enclosed_volume() / sphere;  // measured 0.1 %
  const VolumeMoments m = union_moments({a, b}, Vec3::Zero());
  EXPECT_NEAR(m.volume() / (2 * sphere - lens) - 1, -facet_error, 0.1 * facet_error);
  EXPECT_NEAR(m.centroid().norm(), 0.0, 1e-9);
}

TEST(SolidUnion, AnOpenSurfaceIsNamed) {
  SurfaceMesh open = box_surface(Vec3(1, 1, 1));
  open.name = "sail";
  open.triangles.pop_back();
  try {
    union_moments({box_surface(Vec3(2, 2, 2)), open}, Vec3::Zero());
    FAIL() << "an open surface was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("surface 'sail'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oversea
