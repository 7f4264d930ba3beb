#include "mesh/CellShape.hpp"

#include <stdexcept>

namespace oversea {
namespace {
// Local faces in VTK vertex order, each listed counter-clockwise seen from
// outside the cell, so the right-hand normal points outward.
const std::vector<std::vector<int>> k_tetra_faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
const std::vector<std::vector<int>> k_pyramid_faces = {
    {0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
const std::vector<std::vector<int>> k_prism_faces = {
    {0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
const std::vector<std::vector<int>> k_hexahedron_faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                          {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
}  // namespace

std::string_view to_string(CellShape shape) {
  switch (shape) {
    case CellShape::tetrahedron:
      return "tetrahedron";
    case CellShape::pyramid:
      return "pyramid";
    case CellShape::prism:
      return "prism";
    case CellShape::hexahedron:
      return "hexahedron";
    case CellShape::polyhedron:
      return "polyhedron";
  }
  return "unknown";
}

int vertex_count(CellShape shape) {
  switch (shape) {
    case CellShape::tetrahedron:
      return 4;
    case CellShape::pyramid:
      return 5;
    case CellShape::prism:
      return 6;
    case CellShape::hexahedron:
      return 8;
    case CellShape::polyhedron:
      break;
  }
  throw std::logic_error("vertex_count: a polyhedron has no fixed vertex count");
}

std::span<const std::vector<int>> local_faces(CellShape shape) {
  switch (shape) {
    case CellShape::tetrahedron:
      return k_tetra_faces;
    case CellShape::pyramid:
      return k_pyramid_faces;
    case CellShape::prism:
      return k_prism_faces;
    case CellShape::hexahedron:
      return k_hexahedron_faces;
    case CellShape::polyhedron:
      break;
  }
  throw std::logic_error("local_faces: a polyhedron has explicit faces");
}

}  // namespace oversea
