// NACA four-digit thickness against the published formula and tables
// (Abbott & von Doenhoff 1959, App. I: NACA 0012 ordinates), its maximum at
// 30 % chord, and the outline's area converging to the closed form.
#include "grids/NacaSection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(NacaSection, ThicknessMatchesThePublishedOrdinates) {
  // NACA 0012, y/c in percent at x/c in percent (Abbott & von Doenhoff,
  // App. I, p. 321): 1.25 → 1.894, 5 → 3.555, 10 → 4.683, 30 → 6.002,
  // 50 → 5.294, 80 → 2.623, 100 → 0.126 (the open trailing edge).
  const std::pair<Real, Real> table[] = {{1.25, 1.894}, {5, 3.555},  {10, 4.683}, {30, 6.002},
                                         {50, 5.294},   {80, 2.623}, {100, 0.126}};
  for (const auto& [x, y] : table)
    EXPECT_NEAR(100 * naca_half_thickness(x / 100, 0.12), y, 0.0015) << x;
  // The closed form closes the edge; the sail's NACA 0020 is 20 % thick at 30 %.
  EXPECT_NEAR(naca_half_thickness(1, 0.2, true), 0, 1e-12);
  EXPECT_NEAR(2 * naca_half_thickness(0.3, 0.2), 0.2, 2e-4);
  Real x_max = 0, y_max = 0;
  for (int i = 0; i <= 1000; ++i) {
    const Real y = naca_half_thickness(i / 1000.0, 0.2);
    if (y > y_max) {
      y_max = y;
      x_max = i / 1000.0;
    }
  }
  EXPECT_NEAR(x_max, 0.30, 0.005);
}

TEST(NacaSection, OutlineAreaConvergesToTheClosedForm) {
  // Shoelace area of the polygon: second order in the intervals except at
  // the √x nose, where the cosine spacing keeps it second order too.
  std::vector<Real> errors;
  for (int n : {16, 32, 64}) {
    const std::vector<Vec3> p = naca_outline(0.2, n, true);
    Real area = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& a = p[i];
      const Vec3& b = p[(i + 1) % p.size()];
      area += a.x() * b.y() - b.x() * a.y();
    }
    errors.push_back(std::abs(-0.5 * area - naca_section_area(0.2, true)));
  }
  EXPECT_NEAR(naca_section_area(0.2), 0.68508 * 0.2, 1e-5);
  EXPECT_NEAR(naca_section_area(0.2, true), 0.68088 * 0.2, 1e-5);
  EXPECT_GE(std::log2(errors[0] / errors[1]), 1.8);
  EXPECT_GE(std::log2(errors[1] / errors[2]), 1.8);
}

TEST(NacaSection, SlopeIsTheDerivativeOfTheThickness) {
  for (bool closed : {false, true}) {
    for (Real x : {0.001, 0.05, 0.3, 0.7, 0.99, 1.0}) {
      const Real h = 1e-7;
      const Real lo = std::max(x - h, 0.0), hi = std::min(x + h, 1.0);
      const Real numeric =
          (naca_half_thickness(hi, 0.2, closed) - naca_half_thickness(lo, 0.2, closed)) / (hi - lo);
      EXPECT_NEAR(naca_half_thickness_slope(x, 0.2, closed), numeric,
                  1e-6 * (1 + std::abs(numeric)))
          << "x = " << x;
    }
  }
  EXPECT_THROW(naca_half_thickness_slope(0.0, 0.2), InputError);
}

TEST(NacaSection, RejectsBadInput) {
  EXPECT_THROW(naca_half_thickness(1.2, 0.2), InputError);
  EXPECT_THROW(naca_half_thickness(0.5, 0.0), InputError);
  EXPECT_THROW(naca_outline(0.2, 1), InputError);
  EXPECT_EQ(naca_outline(0.2, 8, true).size(), 16u);
  EXPECT_EQ(naca_outline(0.2, 8, false).size(), 17u);
}

}  // namespace
}  // namespace oversea
