// A wall patch as a body surface: the sphere O-grid's wall closes outward
// and encloses the generator's own body surface volume.
#include "grids/PatchSurface.hpp"

#include <gtest/gtest.h>

#include "GridChecks.hpp"
#include "grids/SphereOGrid.hpp"

namespace oversea {
namespace {

TEST(PatchSurface, SphereWallIsClosedAndOutward) {
  SphereOGridOptions o;
  o.n_per_edge = 4;
  o.n_radial = 3;
  o.first_cell_height = 0.05;
  const GeneratedGrid g = make_sphere_o_grid(o, "ball");
  const auto wall = patch_surface(g.topology, "wall", "ball");
  ASSERT_TRUE(wall.has_value());
  EXPECT_EQ(wall->name, "ball");
  test::expect_closed_outward(*wall);
  EXPECT_EQ(wall->triangles.size(), 2 * 6 * 16u);
  EXPECT_EQ(wall->points.size(), 6 * 16 + 2u);
  EXPECT_NEAR(wall->enclosed_volume(), g.body_surface->enclosed_volume(),
              1e-2 * g.body_surface->enclosed_volume());
  // The outer boundary faces away from the domain: closed, but inward.
  const auto outer = patch_surface(g.topology, "outer", "ball");
  ASSERT_TRUE(outer.has_value());
  EXPECT_TRUE(outer->is_closed_and_oriented());
  EXPECT_LT(outer->enclosed_volume(), 0);
  EXPECT_FALSE(patch_surface(g.topology, "hull", "ball").has_value());
}

}  // namespace
}  // namespace oversea
