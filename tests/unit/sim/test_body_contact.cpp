// Contact between bodies (sim/BodyContact.hpp): a body of several grids (a
// hull and its sail) is one body, paired once with each other body at the
// least clearance over its surfaces, and never with itself.
#include "sim/BodyContact.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/Error.hpp"
#include "support/TestSolids.hpp"

namespace oversea {
namespace {

ComponentGrid grid_with_body(const std::string& name, SurfaceMesh surface,
                             std::optional<std::string> body = std::nullopt) {
  ComponentGrid g;
  g.name = name;
  g.body_surface = std::move(surface);
  g.body = std::move(body);
  return g;
}

TEST(BodyContact, ABodyOfSeveralGridsIsPairedOnceAtItsClosestSurface) {
  // A "tanker" box above a "submarine" of two boxes (hull, and a sail
  // reaching up to 0.5 below the tanker), and a background without a body.
  std::vector<ComponentGrid> grids;
  grids.push_back(ComponentGrid{});
  grids.back().name = "background";
  grids.push_back(
      grid_with_body("tanker", test::box_surface({10, 4, 2}, Mat3::Identity(), Vec3(-5, -2, 0))));
  grids.push_back(grid_with_body(
      "hull", test::box_surface({6, 2, 2}, Mat3::Identity(), Vec3(-3, -1, 5)), "submarine"));
  grids.push_back(grid_with_body(
      "sail", test::box_surface({1, 0.5, 3}, Mat3::Identity(), Vec3(0, -0.25, 2.5)), "submarine"));
  const std::vector<std::string> labels = body_labels(grids, {});
  EXPECT_EQ(labels, (std::vector<std::string>{"background", "tanker", "submarine", "submarine"}));
  const BodyContact contact(grids, labels);
  ASSERT_EQ(contact.n_pairs(), 1u);
  EXPECT_EQ(contact.pair_name(0), "tanker|submarine");
  std::vector<RigidTransform> placed(grids.size());
  std::vector<Real> c = contact.clearances(placed);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0], 0.5, 1e-9);  // the sail's top, not the hull's (3 below)
  // Lift the submarine's two grids together by 0.3: the sail 0.2 from the keel.
  RigidTransform up;
  up.translation = Vec3(0, 0, -0.3);
  placed[2] = placed[3] = up;
  c = contact.clearances(placed);
  EXPECT_NEAR(c[0], 0.2, 1e-9);
  try {
    contact.require_apart(placed, 0.25);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'tanker' and 'submarine' start in contact"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(contact.require_apart(placed, 0.1));
}

}  // namespace
}  // namespace oversea
