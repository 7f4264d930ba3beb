#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "AssemblyTestGrids.hpp"
#include "assembly/CellLocator.hpp"
#include "assembly/InterpolationWeights.hpp"
#include "assembly/PointInCell.hpp"

namespace oversea {
namespace {

TEST(PointInCell, WarpedHexahedron) {
  // One hexahedron with its top face warped (a non-planar face).
  const auto g =
      test::own(test::hex_box({0, 1}, {0, 1}, {0, 1}, [](const Vec3& x, int i, int j, int k) {
        return k == 1 && i == j ? Vec3(x + Vec3(0, 0, 0.3)) : x;
      }));
  EXPECT_TRUE(point_in_cell(g->topology, g->geometry, 0, Vec3(0.5, 0.5, 0.5)));
  EXPECT_TRUE(point_in_cell(g->topology, g->geometry, 0, Vec3(0.05, 0.05, 1.2)));
  EXPECT_FALSE(point_in_cell(g->topology, g->geometry, 0, Vec3(0.5, 0.5, 1.3)));
  EXPECT_FALSE(point_in_cell(g->topology, g->geometry, 0, Vec3(1.01, 0.5, 0.5)));
  EXPECT_TRUE(point_in_cell(g->topology, g->geometry, 0, Vec3(1.0, 0.5, 0.5)));  // on a face
}

TEST(CellLocator, FindsTheCellOfRandomPointsWithAndWithoutHints) {
  const auto g = test::box_grid(Vec3(-1, -2, 0), Vec3(3, 2, 1), 8, 10, 5);
  const CellLocator locator(g->topology, g->geometry);
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(0.001, 0.999);
  Index previous = -1;
  for (int n = 0; n < 500; ++n) {
    const int i = n % 8, j = (n / 8) % 10, k = (n / 80) % 5;
    const Vec3 p(-1 + 0.5 * (i + u(rng)), -2 + 0.4 * (j + u(rng)), 0.2 * (k + u(rng)));
    const Index expected = (k * 10 + j) * 8 + i;
    EXPECT_EQ(locator.locate(p), expected);
    EXPECT_EQ(locator.locate(p, previous), expected);
    previous = expected;
  }
  EXPECT_EQ(locator.locate(Vec3(3.1, 0, 0.5)), -1);
  EXPECT_EQ(locator.locate(Vec3(0, 0, -0.01), 0), -1);
  EXPECT_EQ(locator.neighbours(0).size(), 3u);
}

Real linear(const Vec3& x) {
  return 1.5 + 0.7 * x.x() - 0.3 * x.y() + 0.2 * x.z();
}

TEST(CellLocator, NearSearchTakesPointsJustOutsideTheGrid) {
  // Cells of 0.5 x 0.4 x 0.2: a point 1 % of a cell's height below the
  // bottom face is in no cell, but just outside cell (i, j, 0).
  const auto g = test::box_grid(Vec3(-1, -2, 0), Vec3(3, 2, 1), 8, 10, 5);
  const CellLocator locator(g->topology, g->geometry);
  const Vec3 below(-1 + 0.5 * 2.5, -2 + 0.4 * 6.5, -0.002);
  EXPECT_EQ(locator.locate(below), -1);
  EXPECT_EQ(locator.locate_near(below, 0.05), 6 * 8 + 2);
  // Inside, it is the containing cell; far outside (half a cell), none.
  const Vec3 inside(-1 + 0.5 * 5.5, -2 + 0.4 * 1.5, 0.2 * 3.5);
  EXPECT_EQ(locator.locate_near(inside, 0.05), (3 * 10 + 1) * 8 + 5);
  EXPECT_EQ(locator.locate_near(Vec3(0.25, 0.0, -0.1), 0.05), -1);
  EXPECT_EQ(locator.locate_near(Vec3(3.25, 0.0, 0.5), 0.05), -1);
}

TEST(InterpolationWeights, LinearFitReproducesLinearFieldsIn3D) {
  const std::vector<Vec3> stencil = {{0.1, 0.1, 0.1}, {1.1, 0, 0}, {-0.9, 0.1, 0.2}, {0, 1, 0},
                                     {0.1, -1, 0.1},  {0, 0.1, 1}, {0.2, 0, -1}};
  const Vec3 receptor(0.3, -0.2, 0.25);
  std::vector<Real> w(stencil.size());
  EXPECT_EQ(interpolation_weights(receptor, stencil, {}, w), InterpolationMethod::linear);
  Real sum = 0, f = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    sum += w[i];
    f += w[i] * linear(stencil[i]);
  }
  EXPECT_NEAR(sum, 1.0, 1e-13);
  EXPECT_NEAR(f, linear(receptor), 1e-12);
}

TEST(InterpolationWeights, FlatStencilOfATwoDimensionalGrid) {
  const std::vector<Vec3> stencil = {
      {0, 0, 0.05}, {1, 0, 0.05}, {-1, 0, 0.05}, {0, 1, 0.05}, {0, -1, 0.05}};
  const Vec3 receptor(0.35, -0.4, 0.05);
  std::vector<Real> w(stencil.size());
  EXPECT_EQ(interpolation_weights(receptor, stencil, {}, w), InterpolationMethod::linear);
  Real f = 0;
  for (std::size_t i = 0; i < w.size(); ++i)
    f += w[i] * linear(stencil[i]);
  EXPECT_NEAR(f, linear(receptor), 1e-12);
}

TEST(InterpolationWeights, CollinearOrExtrapolatingStencilFallsBackToInverseDistance) {
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Real> w(line.size());
  // Off the line: the linear fit cannot be exact there.
  EXPECT_EQ(interpolation_weights(Vec3(1, 0.5, 0), line, {}, w),
            InterpolationMethod::inverse_distance);
  EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-14);
  EXPECT_NEAR(w[0], w[2], 1e-14);
  EXPECT_GT(w[1], w[0]);
  // Far outside a good stencil, linear weights leave [−0.5, 1.5].
  const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  std::vector<Real> v(square.size());
  EXPECT_EQ(interpolation_weights(Vec3(4, 4, 0), square, {}, v),
            InterpolationMethod::inverse_distance);
  for (Real x : v) {
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 1.0);
  }
  EXPECT_EQ(interpolation_weights(Vec3(0.5, 0.4, 0), square, {}, v), InterpolationMethod::linear);
}

Real quadratic(const Vec3& x) {
  return linear(x) + 0.4 * x.x() * x.x() - 0.25 * x.y() * x.y() + 0.6 * x.x() * x.y() +
         0.3 * x.z() * x.z() - 0.2 * x.x() * x.z() + 0.1 * x.y() * x.z();
}

// The donor, its face neighbours and theirs on a unit lattice (a diamond of
// 25 points in 3-D, 13 in a 2-D plane).
std::vector<Vec3> two_rings(bool flat) {
  std::vector<Vec3> s;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = flat ? 0 : -2; k <= (flat ? 0 : 2); ++k)
        if (std::abs(i) + std::abs(j) + std::abs(k) <= 2)
          s.emplace_back(0.1 * i, 0.1 * j, flat ? 0.005 : 0.1 * k);
  return s;
}

TEST(InterpolationWeights, QuadraticFitReproducesQuadraticsIn3DAnd2D) {
  for (bool flat : {false, true}) {
    const std::vector<Vec3> stencil = two_rings(flat);
    const Vec3 receptor(0.03, -0.04, flat ? 0.005 : 0.02);
    std::vector<Real> w(stencil.size());
    ASSERT_TRUE(quadratic_interpolation_weights(receptor, stencil, {}, w)) << flat;
    Real f = 0;
    for (std::size_t i = 0; i < w.size(); ++i)
      f += w[i] * quadratic(stencil[i]);
    EXPECT_NEAR(f, quadratic(receptor), 1e-12) << flat;
    // The linear fit on the same points is not exact for it.
    EXPECT_EQ(interpolation_weights(receptor, stencil, {}, w), InterpolationMethod::linear);
    Real g = 0;
    for (std::size_t i = 0; i < w.size(); ++i)
      g += w[i] * quadratic(stencil[i]);
    EXPECT_GT(std::abs(g - quadratic(receptor)), 1e-4) << flat;
  }
}

TEST(InterpolationWeights, QuadraticFitRefusesTooFewOrDegeneratePoints) {
  const std::vector<Vec3> five = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  std::vector<Real> w(five.size());
  EXPECT_FALSE(quadratic_interpolation_weights(Vec3(0.2, 0.1, 0), five, {}, w));
  // A plus sign of 9 points cannot fit the xy term: the fit is not exact.
  std::vector<Vec3> plus;
  for (int i = -2; i <= 2; ++i) {
    plus.emplace_back(0.1 * i, 0, 0);
    if (i != 0)
      plus.emplace_back(0, 0.1 * i, 0);
  }
  std::vector<Real> v(plus.size());
  EXPECT_FALSE(quadratic_interpolation_weights(Vec3(0.03, 0.02, 0), plus, {}, v));
}

}  // namespace
}  // namespace oversea
