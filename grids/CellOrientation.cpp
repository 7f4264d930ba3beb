#include "grids/CellOrientation.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mesh/MeshGeometry.hpp"

namespace oversea {

Real signed_cell_volume(CellShape shape, std::span<const Vec3> vertices) {
  // Divergence theorem, V = (1/3) Σ (c_f − o)·S_f, about the first vertex
  // to keep round-off relative to the cell's size.
  const Vec3 origin = vertices[0];
  Real volume = 0;
  std::vector<Vec3> loop;
  for (const auto& face : local_faces(shape)) {
    loop.clear();
    for (int v : face)
      loop.push_back(vertices[v]);
    Vec3 area, centre;
    polygon_area_centre(loop, area, centre);
    volume += (centre - origin).dot(area);
  }
  return volume / 3;
}

void mirror_cell(CellShape shape, std::span<Index> v) {
  switch (shape) {
    case CellShape::tetrahedron:
      std::swap(v[1], v[2]);
      return;
    case CellShape::pyramid:
      std::swap(v[1], v[3]);
      return;
    case CellShape::prism:
      std::swap(v[1], v[2]);
      std::swap(v[4], v[5]);
      return;
    case CellShape::hexahedron:
      std::swap(v[1], v[3]);
      std::swap(v[5], v[7]);
      return;
    case CellShape::polyhedron:
      break;
  }
  throw std::logic_error("mirror_cell: a polyhedron has no vertex order");
}

bool has_repeated_vertex(std::span<const Index> vertices) {
  for (std::size_t a = 0; a < vertices.size(); ++a) {
    if (std::find(vertices.begin() + a + 1, vertices.end(), vertices[a]) != vertices.end())
      return true;
  }
  return false;
}

}  // namespace oversea
