// `core` spacing of the cartesian-box generator: a uniform core over [from, to]
// with geometric growth toward both box faces (grids/CartesianBox.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/CartesianBox.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

/// The x node coordinates of a box (the first nx + 1 points: j = k = 0).
std::vector<Real> x_nodes(const GeneratedGrid& g, Index nx) {
  std::vector<Real> x(nx + 1);
  for (Index i = 0; i <= nx; ++i)
    x[i] = g.topology.points[i].x();
  return x;
}

/// The y node coordinates (points i = 0, k = 0 of each row).
std::vector<Real> y_nodes(const GeneratedGrid& g, Index nx, Index ny) {
  std::vector<Real> y(ny + 1);
  for (Index j = 0; j <= ny; ++j)
    y[j] = g.topology.points[j * (nx + 1)].y();
  return y;
}

/// Ratio r of n cells h·r, …, h·rⁿ that fill `width`, solved independently of
/// the generator: closed form of the geometric sum, bisection.
Real reference_ratio(Real width, Real h, Index n) {
  auto sum = [&](Real r) {
    return std::abs(r - 1) < 1e-9 ? n * h : h * r * (std::pow(r, n) - 1) / (r - 1);
  };
  Real lo = 0.1, hi = 3.0;
  for (int it = 0; it < 200; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (sum(mid) < width ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Node indices of the core bounds in `x` (-1 where no node hits them exactly).
struct CoreLayout {
  Index first = -1;  ///< node index of `from`
  Index last = -1;   ///< node index of `to`
};

CoreLayout find_core(const std::vector<Real>& x, Real from, Real to) {
  CoreLayout c;
  for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
    if (x[i] == from)
      c.first = i;
    if (x[i] == to)
      c.last = i;
  }
  return c;
}

/// Checks the layout of one axis: exact ends and core bounds, a uniform core
/// of `core_cells`, one growth ratio per side that is the step from the core
/// into the side too. Returns the two ratios (min side, max side).
std::pair<Real, Real> expect_core_axis(const std::vector<Real>& x, Real lo, Real hi, Real from,
                                       Real to, Index core_cells) {
  const Index n = static_cast<Index>(x.size()) - 1;
  EXPECT_EQ(x.front(), lo);
  EXPECT_EQ(x.back(), hi);
  const CoreLayout c = find_core(x, from, to);
  EXPECT_GE(c.first, 0) << "no node exactly at from = " << from;
  EXPECT_GE(c.last, 0) << "no node exactly at to = " << to;
  if (c.first < 0 || c.last < 0)
    return {0, 0};
  EXPECT_EQ(c.last - c.first, core_cells);
  const Real h = (to - from) / core_cells;
  for (Index i = c.first; i < c.last; ++i)
    EXPECT_NEAR(x[i + 1] - x[i], h, 1e-12 * h) << "core cell " << i;
  // Min side: cells c.first−1, c.first−2, … grow by r_min outward.
  Real r_min = c.first > 0 ? (x[c.first] - x[c.first - 1]) / h : 1.0;
  for (Index i = c.first - 1; i > 0; --i) {
    const Real inner = x[i + 1] - x[i], outer = x[i] - x[i - 1];
    EXPECT_NEAR(outer / inner, r_min, 1e-9) << "min-side cell " << i;
  }
  Real r_max = c.last < n ? (x[c.last + 1] - x[c.last]) / h : 1.0;
  for (Index i = c.last + 1; i < n; ++i) {
    const Real inner = x[i] - x[i - 1], outer = x[i + 1] - x[i];
    EXPECT_NEAR(outer / inner, r_max, 1e-9) << "max-side cell " << i;
  }
  for (Index i = 0; i < n; ++i)
    EXPECT_GT(x[i + 1], x[i]);
  return {r_min, r_max};
}

// The background of the peer benchmark (bench/cylinder-overset): 220 × 110
// cells, a 0.08 m core over [−2.5, 10] × [−2.5, 2.5] in [−15, 30] × [−15, 15].
CartesianBoxOptions peer_background() {
  CartesianBoxOptions o;
  o.x_min = -15, o.x_max = 30, o.y_min = -15, o.y_max = 15, o.z_min = -0.05, o.z_max = 0.05;
  o.nx = 220, o.ny = 110, o.nz = 1;
  o.two_d = true;
  o.x_spacing.kind = AxisSpacing::core;
  o.x_spacing.from = -2.5, o.x_spacing.to = 10.0, o.x_spacing.core_cells = 156;
  o.y_spacing.kind = AxisSpacing::core;
  o.y_spacing.from = -2.5, o.y_spacing.to = 2.5, o.y_spacing.core_cells = 62;
  return o;
}

TEST(CartesianBoxCore, PeerBackgroundHasExactEndsUniformCoreAndOneRatioPerSide) {
  const CartesianBoxOptions o = peer_background();
  const GeneratedGrid g = make_cartesian_box(o, "background");
  EXPECT_EQ(g.topology.n_cells(), 220 * 110);
  const auto x = x_nodes(g, o.nx);
  const auto [rx_min, rx_max] = expect_core_axis(x, -15, 30, -2.5, 10.0, 156);
  const auto y = y_nodes(g, o.nx, o.ny);
  const auto [ry_min, ry_max] = expect_core_axis(y, -15, 15, -2.5, 2.5, 62);
  // y is symmetric: 24 cells each side, the same ratio.
  EXPECT_EQ(find_core(y, -2.5, 2.5).first, 24);
  EXPECT_NEAR(ry_min, ry_max, 1e-12);
  for (Real r : {rx_min, rx_max, ry_min, ry_max}) {
    EXPECT_GT(r, 1.0);
    EXPECT_LE(r, k_max_core_growth_ratio);
  }
  const MeshGeometry geo = test::expect_valid_cells(g.topology);
  EXPECT_NEAR(test::total_volume(geo), 45.0 * 30.0 * 0.1, 1e-10);
  // The notes describe the split and the ratios.
  ASSERT_GE(g.notes.size(), 2u);
  EXPECT_NE(g.notes[0].find("core of 156 cells"), std::string::npos) << g.notes[0];
}

TEST(CartesianBoxCore, SplitMakesTheSideRatiosAsEqualAsIntegerCountsAllow) {
  const CartesianBoxOptions o = peer_background();
  const auto x = x_nodes(make_cartesian_box(o, "background"), o.nx);
  const Index n_left = find_core(x, -2.5, 10.0).first;
  const Index outer = 220 - 156;
  const Real h = 12.5 / 156;
  auto mismatch = [&](Index k) {
    return std::abs(std::log(reference_ratio(12.5, h, k) / reference_ratio(20.0, h, outer - k)));
  };
  // The 12.5 m side gets fewer cells than the 20 m side, and moving one cell
  // either way would make the ratios differ more.
  EXPECT_LT(n_left, outer - n_left);
  EXPECT_LE(mismatch(n_left), mismatch(n_left - 1));
  EXPECT_LE(mismatch(n_left), mismatch(n_left + 1));
  // The ratios are those the sides need to end on the faces (independent solve).
  EXPECT_NEAR((x[n_left] - x[n_left - 1]) / h, reference_ratio(12.5, h, n_left), 1e-9);
  EXPECT_NEAR((x[n_left + 157] - x[n_left + 156]) / h, reference_ratio(20.0, h, outer - n_left),
              1e-9);
}

TEST(CartesianBoxCore, CoreOnAFaceSendsEveryOuterCellToTheOtherSide) {
  CartesianBoxOptions o;
  o.x_min = 0, o.x_max = 10, o.nx = 40, o.ny = 1, o.nz = 1;
  o.x_spacing.kind = AxisSpacing::core;
  o.x_spacing.from = 0, o.x_spacing.to = 2, o.x_spacing.core_cells = 20;
  const auto x = x_nodes(make_cartesian_box(o, "wall"), o.nx);
  const auto [r_min, r_max] = expect_core_axis(x, 0, 10, 0, 2, 20);
  EXPECT_EQ(find_core(x, 0, 2).first, 0);
  EXPECT_EQ(r_min, 1.0);  // no min side: expect_core_axis's placeholder
  EXPECT_NEAR(r_max, reference_ratio(8.0, 0.1, 20), 1e-9);
}

TEST(CartesianBoxCore, SidesThatFitWholeCoreCellsAreUniform) {
  CartesianBoxOptions o;
  o.x_min = 0, o.x_max = 10, o.nx = 100, o.ny = 1, o.nz = 1;
  o.x_spacing.kind = AxisSpacing::core;
  o.x_spacing.from = 2.5, o.x_spacing.to = 5, o.x_spacing.core_cells = 25;
  const auto x = x_nodes(make_cartesian_box(o, "even"), o.nx);
  const auto [r_min, r_max] = expect_core_axis(x, 0, 10, 2.5, 5, 25);
  EXPECT_NEAR(r_min, 1.0, 1e-12);
  EXPECT_NEAR(r_max, 1.0, 1e-12);
  EXPECT_EQ(find_core(x, 2.5, 5).first, 25);
  for (Index i = 0; i < 100; ++i)
    EXPECT_NEAR(x[i + 1] - x[i], 0.1, 1e-12);
}

TEST(CartesianBoxCore, BadOptionsAreInputErrorsNamingTheKey) {
  using test::expect_input_error;
  auto box = [](Real from, Real to, Index core_cells, Index cells) {
    CartesianBoxOptions o;
    o.x_min = 0, o.x_max = 10, o.nx = cells;
    o.x_spacing.kind = AxisSpacing::core;
    o.x_spacing.from = from, o.x_spacing.to = to, o.x_spacing.core_cells = core_cells;
    return [o] { make_cartesian_box(o, "bg"); };
  };
  expect_input_error(box(-1, 6, 20, 40), {"grid 'bg'", "x_spacing", "from", "x_min"});
  expect_input_error(box(4, 11, 20, 40), {"x_spacing", "to", "x_max"});
  expect_input_error(box(6, 4, 20, 40), {"from", "to"});
  expect_input_error(box(4, 6, 40, 40), {"core_cells", "40"});
  expect_input_error(box(4, 6, 50, 40), {"core_cells"});
  expect_input_error(box(4, 6, 0, 40), {"core_cells"});
  // A whole-box core, and one cell for two sides.
  expect_input_error(box(0, 10, 20, 40), {"from", "to", "uniform"});
  expect_input_error(box(4, 6, 20, 21), {"core_cells", "each needs at least one"});
  // 180 cells for 8 m of sides at h = 0.1 m: they would be finer than the core.
  expect_input_error(box(4, 6, 20, 200), {"core_cells", "growth ratio", "finer than the core"});
  // 1 cell for each 4 m side: ratio 40.
  expect_input_error(box(4, 6, 20, 22), {"core_cells", "growth ratio", "1.3", "abrupt"});
}

TEST(CartesianBoxCore, ReadFromTheCaseFile) {
  const std::string yaml =
      "type: cartesian-box\n"
      "min: [-15.0, -15.0, -0.05]\n"
      "max: [30.0, 15.0, 0.05]\n"
      "cells: [220, 110, 1]\n"
      "two_d: true\n"
      "stretching:\n"
      "  x: {kind: core, from: -2.5, to: 10.0, core_cells: 156}\n"
      "  y: {kind: core, from: -2.5, to: 2.5, core_cells: 62}\n";
  const GeneratedGrid g = generate_grid(CaseDocument::parse(yaml, "case.yaml", {}).root(), "bg");
  EXPECT_EQ(g.topology.n_cells(), 220 * 110);
  const auto x = x_nodes(g, 220);
  expect_core_axis(x, -15, 30, -2.5, 10.0, 156);
  // Missing and misspelt keys are named with their position.
  test::expect_input_error(
      [] {
        generate_grid(CaseDocument::parse("type: cartesian-box\nmin: [0, 0, 0]\nmax: [1, 1, 1]\n"
                                          "cells: [4, 4, 4]\n"
                                          "stretching: {x: {kind: core, from: 0.2, to: 0.4}}\n",
                                          "case.yaml", {})
                          .root(),
                      "bg");
      },
      {"case.yaml:5", "core_cells"});
  test::expect_input_error(
      [] {
        generate_grid(CaseDocument::parse("type: cartesian-box\nmin: [0, 0, 0]\nmax: [1, 1, 1]\n"
                                          "cells: [4, 4, 4]\nstretching: {x: {kind: core, from: "
                                          "0.2, to: 0.4, core_cells: 2, core_cell: 2}}\n",
                                          "case.yaml", {})
                          .root(),
                      "bg");
      },
      {"case.yaml:5", "core_cell"});
}

}  // namespace
}  // namespace oversea
