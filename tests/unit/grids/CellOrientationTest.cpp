// Cell orientation: the four standard shapes have the right volume in VTK
// order, their mirror image the opposite one.
#include "grids/CellOrientation.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace oversea {
namespace {

struct ShapeCase {
  CellShape shape;
  std::vector<Vec3> points;  // VTK order
  Real volume;
};

std::vector<ShapeCase> unit_shapes() {
  return {
      {CellShape::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1.0 / 6},
      {CellShape::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}, 1.0 / 3},
      {CellShape::prism, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}}, 0.5},
      {CellShape::hexahedron,
       {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
       1.0},
  };
}

TEST(CellOrientation, MirrorReversesTheVolumeOfEveryShape) {
  for (const ShapeCase& c : unit_shapes()) {
    SCOPED_TRACE(std::string(to_string(c.shape)));
    EXPECT_NEAR(signed_cell_volume(c.shape, c.points), c.volume, 1e-15);
    std::vector<Index> order(c.points.size());
    std::iota(order.begin(), order.end(), 0);
    mirror_cell(c.shape, order);
    std::vector<Vec3> mirrored;
    for (Index v : order)
      mirrored.push_back(c.points[v]);
    EXPECT_NEAR(signed_cell_volume(c.shape, mirrored), -c.volume, 1e-15);
    EXPECT_FALSE(has_repeated_vertex(order));
  }
  const std::vector<Index> collapsed = {0, 1, 2, 1};
  EXPECT_TRUE(has_repeated_vertex(collapsed));
}

}  // namespace
}  // namespace oversea
