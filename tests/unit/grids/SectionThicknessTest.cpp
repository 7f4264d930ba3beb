// Appendage section shapes (grids/SectionThickness.hpp): the NACA family,
// and SUBOFF's sail and stern appendage sections against the numbers of
// Groves, Huang & Chang (1989) as shared/reference/suboff_hull.json gives
// them: closure, the sail's parallel middle, smooth joins, and slopes.
#include "grids/SectionThickness.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grids/AppendageForm.hpp"
#include "grids/NacaSection.hpp"

namespace oversea {
namespace {

// Feet along the sail from the hull's nose, as a chord fraction.
Real sail_fraction(Real feet) {
  return (feet - 3.032986) / (4.241319 - 3.032986);
}

void expect_slopes_match(const SectionThickness& s, const char* what) {
  for (Real x : {0.01, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 0.95, 0.999}) {
    const Real h = 1e-7;
    const Real numeric = (s.half_thickness(x + h) - s.half_thickness(x - h)) / (2 * h);
    EXPECT_NEAR(s.slope(x), numeric, 1e-5 * (1 + std::abs(numeric))) << what << ", x = " << x;
  }
}

TEST(SectionThickness, NacaIsTheClosedEdgeFourDigitSection) {
  const SectionThickness s = SectionThickness::naca(0.15);
  for (Real x : {0.0, 0.1, 0.5, 1.0})
    EXPECT_EQ(s.half_thickness(x), naca_half_thickness(x, 0.15, true));
  EXPECT_EQ(s.thickness_ratio(), 0.15);
  EXPECT_EQ(s.describe(), "NACA 0015");
  expect_slopes_match(s, "NACA 0015");
}

TEST(SectionThickness, SuboffSailFollowsThePublishedPieces) {
  const SectionThickness s = SectionThickness::suboff_sail();
  const Real chord = 4.241319 - 3.032986;  // 1.208333 ft
  EXPECT_NEAR(chord, 1.208333, 1e-6);
  EXPECT_NEAR(s.half_thickness(0.0), 0.0, 1e-12);
  EXPECT_NEAR(s.half_thickness(1.0), 0.0, 1e-12);
  // Zmax = 0.109375 ft on the parallel middle, 3.358507 to 3.559028 ft.
  for (Real feet : {3.36, 3.45, 3.55})
    EXPECT_NEAR(s.half_thickness(sail_fraction(feet)) * chord, 0.109375, 1e-9);
  EXPECT_NEAR(s.thickness_ratio(), 2 * 0.109375 / chord, 1e-12);  // 0.181
  // The pieces meet: thickness and slope continuous at both joins.
  for (Real joint : {3.358507, 3.559028}) {
    const Real x = sail_fraction(joint);
    EXPECT_NEAR(s.half_thickness(x - 1e-9), s.half_thickness(x + 1e-9), 1e-6);
    EXPECT_NEAR(s.slope(x - 1e-6), s.slope(x + 1e-6), 2e-3);
  }
  // Round nose: y_t ∝ √x near the leading edge.
  EXPECT_NEAR(s.half_thickness(4e-6) / s.half_thickness(1e-6), 2.0, 0.01);
  expect_slopes_match(s, "SUBOFF sail");
}

TEST(SectionThickness, SuboffFinIsThePublishedPolynomial) {
  const SectionThickness s = SectionThickness::suboff_fin();
  const Real x = 0.3;
  EXPECT_NEAR(s.half_thickness(x),
              0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2852 * x * x * x -
                  0.1045 * x * x * x * x,
              1e-15);
  EXPECT_NEAR(s.half_thickness(1.0), 0.0, 1e-4);  // closed, to the coefficients' rounding
  EXPECT_NEAR(s.thickness_ratio(), 0.20, 0.002);  // "about 20 % thick"
  expect_slopes_match(s, "SUBOFF fin");
}

TEST(SectionThickness, TaperAboutTheTrailingEdgeKeepsItStraight) {
  // SUBOFF's stern appendages taper with a straight trailing edge.
  AppendageFormOptions o;
  o.profile = SectionProfile::suboff_fin;
  o.chord = 0.75;
  o.span = 0.5;
  o.taper = 0.5 / 0.75;
  o.taper_axis = 1.0;
  o.root_depth = 0.1;
  const AppendageForm form(o);
  const Real te = form.point(0.0, form.ring_length() / 2).x();
  for (Real z : {0.1, 0.2, 0.4})
    EXPECT_NEAR(form.point(z, form.ring_length() / 2).x(), te, 1e-12) << "z = " << z;
  EXPECT_GT(form.point(0.4, 0.0).x(), form.point(0.0, 0.0).x());  // the leading edge sweeps
}

}  // namespace
}  // namespace oversea
