#include "grids/WallClustering.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "GridChecks.hpp"

namespace oversea {
namespace {

Real sum_of(const WallClustering& c) {
  return std::accumulate(c.thicknesses.begin(), c.thicknesses.end(), 0.0);
}

TEST(WallClustering, MaxRatioTakesFewestLayersAndFitsLengthExactly) {
  const Real length = 1.0, h1 = 0.01, g = 1.2;
  const WallClustering c = clustering_by_max_ratio(length, h1, g, "test: ");
  const Index n = c.n_layers();
  // n is the smallest count: n − 1 layers at the maximum ratio fall short.
  EXPECT_LT(h1 * (std::pow(g, n - 1) - 1) / (g - 1), length);
  EXPECT_GE(h1 * (std::pow(g, n) - 1) / (g - 1), length);
  EXPECT_LE(c.growth_ratio, g);
  EXPECT_GT(c.growth_ratio, 1.0);
  EXPECT_EQ(c.first(), h1);
  for (Index k = 0; k + 1 < n; ++k) {
    EXPECT_NEAR(c.thicknesses[k + 1] / c.thicknesses[k], c.growth_ratio, 1e-12);
  }
  EXPECT_NEAR(sum_of(c), length, 1e-14);
  const auto x = c.coordinates();
  ASSERT_EQ(static_cast<Index>(x.size()), n + 1);
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), length);
  EXPECT_NE(c.describe().find("layers"), std::string::npos);
}

TEST(WallClustering, MaxRatioOfOneGivesUniformCount) {
  const WallClustering exact = clustering_by_max_ratio(1.0, 0.25, 1.0, "test: ");
  EXPECT_EQ(exact.n_layers(), 4);
  EXPECT_NEAR(exact.growth_ratio, 1.0, 1e-12);
  const WallClustering rounded = clustering_by_max_ratio(1.0, 0.3, 1.0, "test: ");
  EXPECT_EQ(rounded.n_layers(), 4);  // 3 · 0.3 < 1 ≤ 4 · 0.3
  EXPECT_EQ(rounded.first(), 0.3);
  EXPECT_NEAR(sum_of(rounded), 1.0, 1e-14);
  const WallClustering single = clustering_by_max_ratio(2.0, 2.0, 1.3, "test: ");
  EXPECT_EQ(single.n_layers(), 1);
}

TEST(WallClustering, GivenCountSolvesRatio) {
  const WallClustering grow = clustering_by_count(2.0, 0.01, 30, "test: ");
  EXPECT_EQ(grow.n_layers(), 30);
  EXPECT_EQ(grow.first(), 0.01);
  EXPECT_GT(grow.growth_ratio, 1.0);
  EXPECT_NEAR(0.01 * (std::pow(grow.growth_ratio, 30) - 1) / (grow.growth_ratio - 1), 2.0, 1e-12);
  EXPECT_NEAR(sum_of(grow), 2.0, 1e-14);
  EXPECT_EQ(grow.coordinates().back(), 2.0);

  // More layers than first_cell_height allows at ratio 1: the layers shrink.
  const WallClustering shrink = clustering_by_count(1.0, 0.2, 10, "test: ");
  EXPECT_LT(shrink.growth_ratio, 1.0);
  EXPECT_NEAR(sum_of(shrink), 1.0, 1e-14);
}

TEST(WallClustering, GivenRatioAndUniform) {
  const WallClustering c = clustering_by_ratio(3.0, 10, 1.1, "test: ");
  for (Index k = 0; k + 1 < 10; ++k) {
    EXPECT_NEAR(c.thicknesses[k + 1] / c.thicknesses[k], 1.1, 1e-12);
  }
  EXPECT_NEAR(sum_of(c), 3.0, 1e-14);
  const WallClustering toward_end = clustering_by_ratio(3.0, 10, 0.9, "test: ");
  EXPECT_GT(toward_end.first(), toward_end.last());

  const WallClustering u = uniform_clustering(2.0, 8, "test: ");
  for (Real h : u.thicknesses)
    EXPECT_NEAR(h, 0.25, 1e-15);
  EXPECT_EQ(u.growth_ratio, 1.0);
}

TEST(WallClustering, BothEndsClustersSymmetrically) {
  const Real length = 2.0, h_end = 0.02;
  const Index n = 40;
  const WallClustering c = both_ends_clustering(length, n, h_end, "test: ");
  ASSERT_EQ(c.n_layers(), n);
  EXPECT_NEAR(c.first(), h_end, 1e-12);
  EXPECT_NEAR(c.last(), h_end, 1e-12);
  EXPECT_NEAR(sum_of(c), length, 1e-14);
  for (Index k = 0; k < n / 2 - 1; ++k) {
    EXPECT_GT(c.thicknesses[k + 1], c.thicknesses[k]);
    EXPECT_NEAR(c.thicknesses[k], c.thicknesses[n - 1 - k], 1e-12);
  }
  EXPECT_GT(c.growth_ratio, 1.0);
  // Asking for the uniform spacing gives uniform layers.
  const WallClustering u = both_ends_clustering(length, n, length / n, "test: ");
  EXPECT_NEAR(u.first(), length / n, 1e-15);
}

TEST(WallClustering, BadArgumentsAreInputErrors) {
  using test::expect_input_error;
  expect_input_error([] { clustering_by_max_ratio(1.0, 2.0, 1.2, "grid 'g': "); },
                     {"grid 'g'", "first_cell_height"});
  expect_input_error([] { clustering_by_max_ratio(1.0, 0.0, 1.2, "grid 'g': "); },
                     {"first_cell_height"});
  expect_input_error([] { clustering_by_max_ratio(1.0, 0.1, 0.9, "grid 'g': "); },
                     {"growth_ratio"});
  expect_input_error([] { clustering_by_max_ratio(1.0, 1e-9, 1.0, "grid 'g': "); }, {"layers"});
  expect_input_error([] { clustering_by_max_ratio(-1.0, 0.1, 1.2, "grid 'g': "); }, {"length"});
  expect_input_error([] { clustering_by_count(1.0, 0.1, 0, "grid 'g': "); }, {"layer count"});
  expect_input_error([] { clustering_by_ratio(1.0, 5, 0.0, "grid 'g': "); }, {"growth_ratio"});
  expect_input_error([] { uniform_clustering(1.0, -3, "grid 'g': "); }, {"layer count"});
  expect_input_error([] { both_ends_clustering(1.0, 10, 0.2, "grid 'g': "); },
                     {"first_cell_height"});
}

}  // namespace
}  // namespace oversea
