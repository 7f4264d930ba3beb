// Grid families (grids/GridFamily.hpp): the √2 ratio, counts and spacings
// scaled, and a spheroid's O-grid family converging at second order with
// the ratio the family claims.
#include "grids/GridFamily.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "GridChecks.hpp"
#include "core/CaseFile.hpp"
#include "grids/GridGenerators.hpp"

namespace oversea {
namespace {

TEST(GridFamily, LevelsScaleCountsSpacingsAndGrowth) {
  const GridFamily coarse(GridLevel::coarse), medium, fine(GridLevel::fine);
  EXPECT_NEAR(fine.ratio(), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(coarse.ratio() * fine.ratio(), 1.0, 1e-15);
  EXPECT_EQ(medium.count(48), 48);
  EXPECT_EQ(fine.count(48), 68);    // 67.88
  EXPECT_EQ(coarse.count(48), 34);  // 33.94
  EXPECT_EQ(fine.count(1), 1);      // a 2-D grid stays 2-D
  EXPECT_EQ(fine.count(0), 0);      // "derive it" stays "derive it"
  EXPECT_EQ(fine.even_count(48), 68);
  EXPECT_EQ(coarse.even_count(50), 36);  // 35.4 rounded to an even 36
  EXPECT_NEAR(fine.spacing(0.01), 0.01 / std::sqrt(2.0), 1e-15);
  // The same length filled by √2 times the layers.
  EXPECT_NEAR(std::log(fine.growth(1.2)) * fine.ratio(), std::log(1.2), 1e-14);
  EXPECT_EQ(to_string(GridLevel::coarse), "coarse");
}

TEST(GridFamily, SpheroidFamilyConvergesAtSecondOrderWithTheRatio) {
  const std::string yaml = R"(type: body-of-revolution
profile: {type: spheroid, semi_axis_x: 2.0, semi_axis_r: 0.5}
n_axial: 32
n_around: 24
outer_distance: 0.5
first_cell_height: 0.01
growth_ratio: 1.2
)";
  const CaseDocument doc = CaseDocument::parse(yaml, "family.yaml", {});
  const Real exact = 4.0 / 3 * std::numbers::pi * 2.0 * 0.5 * 0.5;
  Real error[3];
  Index cells[3];
  int q = 0;
  for (GridLevel level : {GridLevel::coarse, GridLevel::medium, GridLevel::fine}) {
    const GeneratedGrid g = generate_grid(doc.root(), "hull", GridFamily(level));
    error[q] = std::abs(g.body_surface->enclosed_volume() - exact);
    cells[q] = g.topology.n_cells();
    ++q;
  }
  // Cells grow by about 2√2 per level (√2 in each of three directions).
  EXPECT_NEAR(static_cast<Real>(cells[1]) / cells[0], 2 * std::sqrt(2.0), 0.3);
  EXPECT_NEAR(static_cast<Real>(cells[2]) / cells[1], 2 * std::sqrt(2.0), 0.3);
  // The surface's volume error falls like h²: a factor 2 per level.
  const Real p1 = std::log(error[0] / error[1]) / std::log(std::sqrt(2.0));
  const Real p2 = std::log(error[1] / error[2]) / std::log(std::sqrt(2.0));
  EXPECT_NEAR(p1, 2.0, 0.15);
  EXPECT_NEAR(p2, 2.0, 0.15);
}

}  // namespace
}  // namespace oversea
