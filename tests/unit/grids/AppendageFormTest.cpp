// The sail and fin form (grids/AppendageForm.hpp): the NACA outline with its
// rounded trailing edge, the taper and the caps, the ring walk with its
// flats, the analytic normal against the surface's tangents, the volume
// against direct quadrature, and SUBOFF's elliptic sail cap against the
// report's equation.
#include "grids/AppendageForm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "GridChecks.hpp"
#include "grids/NacaSection.hpp"
#include "grids/SectionThickness.hpp"

namespace oversea {
namespace {

AppendageFormOptions sail() {
  AppendageFormOptions o;  // the STR-like sail: 1.5 D chord, 6/7 D span, NACA 0020
  o.chord = 12.0;
  o.thickness_ratio = 0.20;
  o.span = 6.857;
  o.root_depth = 1.0;
  return o;
}

TEST(AppendageForm, OutlineIsTheNacaSectionWithARoundedEdge) {
  const AppendageForm form(sail());
  EXPECT_NEAR(form.outline_point(0).x(), 0.0, 1e-15);  // leading edge
  EXPECT_NEAR(form.outline_normal(0).x(), -1.0, 1e-12);
  // Points of the sides lie on the thickness distribution.
  for (Real q = 1; q < form.samples() / 2 - 200; q += 97) {
    const auto p = form.outline_point(q);
    EXPECT_NEAR(std::abs(p.y()), naca_half_thickness(p.x(), 0.2, true), 1e-12);
  }
  // The area: the closed-edge section's less the sliver the rounding cuts.
  EXPECT_LT(form.section_area(), naca_section_area(0.2, true));
  EXPECT_GT(form.section_area(), naca_section_area(0.2, true) - 1e-4);
  // Halfway round the outline is the trailing edge's circle on the chord line.
  const auto te = form.outline_point(form.samples() / 2);
  EXPECT_NEAR(te.y(), 0.0, 1e-12);
  EXPECT_NEAR(form.outline_normal(form.samples() / 2).x(), 1.0, 1e-12);
  // The circle sits where the wedge (half-angle 13.6 deg for NACA 0020) is 2r
  // thick, 3.25 r short of the sharp edge.
  const Real r = 0.002;
  EXPECT_NEAR(te.x(), 1 - 3.25 * r, 0.05 * r);
}

TEST(AppendageForm, TaperAndCaps) {
  AppendageFormOptions o = sail();
  o.taper = 0.8;
  const AppendageForm form(o);
  EXPECT_EQ(form.taper(-0.5), 1.0);
  EXPECT_NEAR(form.taper(o.span), 0.8, 1e-15);
  EXPECT_EQ(form.cap_blend(2.0), 1.0);
  EXPECT_EQ(form.cap_blend(form.z_tip_end()), 0.0);
  EXPECT_EQ(form.cap_blend(form.z_root_end()), 0.0);
  // The tip cap is half the tip's thickness high; at the tip the section is
  // the flat, the chord at the cap less the cap's height at each edge.
  const Real cap = 0.5 * 0.2 * 12.0 * 0.8;
  EXPECT_NEAR(form.z_tip_end() - form.z_cap_start(), cap, 1e-12);
  const Real chord_at_cap = 12.0 * form.taper(form.z_cap_start());
  EXPECT_NEAR(form.section_length(form.z_tip_end()) / form.taper(form.z_tip_end()),
              (chord_at_cap - 2 * cap) / form.taper(form.z_cap_start()), 1e-9);
  EXPECT_EQ(form.section_thickness(form.z_tip_end()), 0.0);
  EXPECT_NEAR(form.section_thickness(0.0), 0.2 * 12.0, 2e-3);
  // The root end: root_depth below the root plane, then a cap of half the
  // root's thickness.
  EXPECT_NEAR(form.z_root_end(), -1.0 - 1.2, 1e-12);
}

TEST(AppendageForm, RingWalkFoldsAtTheEnds) {
  const AppendageForm form(sail());
  const Real length = form.ring_length();
  // At the tip every ring point is on the chord line, and the two sides
  // meet: r and its mirror length − r are one point.
  for (Real r : {0.0, 100.0, 1000.0, 2048.5, 3000.0, length / 2}) {
    const Vec3 a = form.point(form.z_tip_end(), r), b = form.point(form.z_tip_end(), length - r);
    EXPECT_NEAR(a.y(), 0.0, 1e-15);
    EXPECT_NEAR((a - b).norm(), 0.0, 1e-9) << "r = " << r;
  }
  // Off the caps the flats have no length: the points either side of each
  // coincide.
  const auto samples = form.ring_samples();
  EXPECT_EQ(samples.front(), 0.0);
  EXPECT_EQ(samples.back(), length);
  Real flat = 0;
  for (std::size_t q = 1; q < samples.size(); ++q)
    flat = std::max(flat, (form.point(2.0, samples[q]) - form.point(2.0, samples[q - 1])).norm());
  EXPECT_LT(flat, 0.02);  // the outline's own sample spacing, no jump
}

TEST(AppendageForm, NormalIsOrthogonalToTheSurfaceTangents) {
  AppendageFormOptions o = sail();
  o.taper = 0.7;
  const AppendageForm form(o);
  const Real h = 1e-6;
  const Real length = form.ring_length();
  for (Real z : {-2.15, -1.8, -0.3, 2.0, 5.5, 6.0, 6.5, 6.85}) {
    for (Real r : {300.0, 1000.0, 1900.0, 2100.0, 2500.0, 3800.0}) {
      const Vec3 n = form.normal(z, r);
      const Vec3 along = (form.point(z + h, r) - form.point(z - h, r)) / (2 * h);
      const Vec3 around = (form.point(z, r + 0.25) - form.point(z, r - 0.25)) / 0.5;
      EXPECT_NEAR(n.dot(along.normalized()), 0.0, 1e-5) << "z = " << z << ", r = " << r;
      if (around.norm() > 1e-9) {
        EXPECT_NEAR(n.dot(around.normalized()), 0.0, 2e-3) << "z = " << z << ", r = " << r;
      }
      EXPECT_GT(n.dot(form.point(z, r) - Vec3(6.0, 0.0, z)), 0.0) << "z = " << z << ", r = " << r;
    }
    // At the edges and across the flats.
    for (Real r : {0.0, length / 4, length / 2, 3 * length / 4}) {
      const Vec3 n = form.normal(z, r);
      const Vec3 along = (form.point(z + h, r) - form.point(z - h, r)) / (2 * h);
      EXPECT_NEAR(n.dot(along.normalized()), 0.0, 1e-5) << "z = " << z << ", r = " << r;
    }
  }
}

TEST(AppendageForm, VolumeMatchesDirectQuadrature) {
  AppendageFormOptions o = sail();
  o.taper = 0.75;
  const AppendageForm form(o);
  // The section's area at z from its own points (shoelace over the ring
  // samples), integrated by the midpoint rule.
  const auto r = form.ring_samples();
  const int n = 20000;
  const Real z0 = form.z_root_end(), height = form.z_tip_end() - z0;
  Real v = 0;
  for (int q = 0; q < n; ++q) {
    const Real z = z0 + (q + 0.5) * height / n;
    Real area = 0;
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
      const Vec3 a = form.point(z, r[k]), b = form.point(z, r[k + 1]);
      area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    v += area * height / n;
  }
  EXPECT_NEAR(v / form.volume(), 1.0, 1e-6);
}

// SUBOFF's sail at model scale (suboff-appended.yaml): chord 1.208333 ft, the
// uniform profile to 1.507813 ft from the axis, the cap to 1.5625 ft.
AppendageFormOptions suboff_sail() {
  AppendageFormOptions o;
  o.profile = SectionProfile::suboff_sail;
  o.chord = 1.208333 * 0.3048;
  o.span = 0.27625;
  o.tip_cap = 0.5 * 0.109375 * 0.3048;  // half the largest half-thickness
  o.tip_cap_shape = TipCapShape::elliptic;
  o.root_depth = 0.02;
  return o;
}

TEST(AppendageForm, EllipticCapIsTheSuboffReportsEquation) {
  const AppendageForm form(suboff_sail());
  const SectionThickness section = SectionThickness::suboff_sail();
  const Real chord = 1.208333 * 0.3048, base = form.z_cap_start();
  // Every cap point satisfies z2 = [z1² − (2(y − y0))²]^½ with y − y0 its
  // height above the cap's base, z2 its half-thickness and z1 the
  // section's there (Groves, Huang & Chang 1989). Away from the rounded
  // trailing edge, to the outline's sampling.
  Real worst = 0;
  int checked = 0;
  const auto ring = form.ring_samples();  // the outline's samples and the flats'
  for (int station = 0; station <= 16; ++station) {
    const Real z = base + (form.z_tip_end() - base) * station / 16.0;
    for (std::size_t k = 0; k < ring.size(); k += 7) {
      const Vec3 p = form.point(z, ring[k]);
      if (p.x() < 0.01 * chord || p.x() > 0.97 * chord)
        continue;
      const Real z1 = chord * section.half_thickness(p.x() / chord), height = p.z() - base;
      ASSERT_LE(2 * height, z1 + 1e-12) << "z = " << z << ", r = " << ring[k];
      worst = std::max(worst, std::abs(std::abs(p.y()) - std::sqrt(z1 * z1 - 4 * height * height)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
  // m, of a 0.033 m half-thickness (at the crest, z2 → 0, √ of a difference).
  EXPECT_LT(worst, 1e-8);
  // The crest is the fold: both sides meet on the chord plane, with the
  // apex (the report's 1.5625 ft from the axis) above the parallel part.
  Real apex = 0;
  for (Real r : ring) {
    const Vec3 a = form.point(form.z_tip_end(), r);
    const Vec3 b = form.point(form.z_tip_end(), form.ring_length() - r);
    EXPECT_NEAR(a.y(), 0.0, 1e-15);
    EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << "r = " << r;
    apex = std::max(apex, a.z());
  }
  EXPECT_NEAR(apex, form.z_tip_end(), 1e-12);
  EXPECT_NEAR(apex + 0.2, 1.5625 * 0.3048, 1e-5);  // root plane 0.2 m from the axis
}

TEST(AppendageForm, EllipticCapNormalIsOrthogonalToTheSurfaceTangents) {
  AppendageFormOptions o = sail();
  o.taper = 0.7;
  o.tip_cap_shape = TipCapShape::elliptic;
  const AppendageForm form(o);
  const Real h = 1e-6, base = form.z_cap_start();
  const Real length = form.ring_length();
  // (At the tip itself σ's slope is infinite: the ring's tangent only.)
  for (Real z : {base + 0.05, base + 0.3, base + 0.7, form.z_tip_end() - 0.01, form.z_tip_end()}) {
    for (Real r : {0.0, 300.0, 1000.0, length / 4, 1900.0, 2100.0, 2500.0, 3800.0}) {
      const Vec3 n = form.normal(z, r);
      const Vec3 along = z < form.z_tip_end() ? form.point(z + h, r) - form.point(z - h, r)
                                              : Vec3(n.y(), -n.x(), 0.0);
      const Vec3 around = (form.point(z, r + 0.25) - form.point(z, r - 0.25)) / 0.5;
      EXPECT_NEAR(n.dot(along.normalized()), 0.0, 1e-4) << "z = " << z << ", r = " << r;
      if (around.norm() > 1e-9) {
        EXPECT_NEAR(n.dot(around.normalized()), 0.0, 2e-3) << "z = " << z << ", r = " << r;
      }
      EXPECT_GT(n.dot(form.point(z, r) - Vec3(6.0, 0.0, base - 1.0)), 0.0)
          << "z = " << z << ", r = " << r;
    }
  }
  // At the crest the normal leans from −x at the leading end through +z to
  // +x at the trailing end, and the two sides agree (the fold).
  const Vec3 middle = form.normal(form.z_tip_end(), form.ring_length() / 2 - 1500);
  EXPECT_NEAR(middle.y(), 0.0, 1e-15);
  EXPECT_GT(middle.z(), 0.9);
  EXPECT_LT(form.normal(form.z_tip_end(), 0.0).x(), -0.2);
  EXPECT_GT(form.normal(form.z_tip_end(), length / 2).x(), 0.15);
  EXPECT_NEAR(
      (form.normal(form.z_tip_end(), 700.0) - form.normal(form.z_tip_end(), length - 700.0)).norm(),
      0.0, 1e-12);
}

TEST(AppendageForm, BadOptionsAreNamed) {
  AppendageFormOptions o = sail();
  o.tip_cap = 7.0;
  test::expect_input_error([&] { AppendageForm{o}; }, {"tip_cap"});
  o = sail();
  o.tip_cap = 3.5;  // above a quarter of the chord
  test::expect_input_error([&] { AppendageForm{o}; }, {"tip_cap", "quarter of the chord"});
  o = sail();
  o.thickness_ratio = 0.6;
  test::expect_input_error([&] { AppendageForm{o}; }, {"thickness_ratio"});
  o = sail();
  o.trailing_edge_radius = 0.1;
  test::expect_input_error([&] { AppendageForm{o}; }, {"trailing_edge_radius"});
}

}  // namespace
}  // namespace oversea
