#include "assembly/OversetGrid.hpp"

#include "core/Error.hpp"

namespace oversea {

OversetGrid make_overset_grid(std::string name, const MeshTopology& topology,
                              const MeshGeometry& geometry, const SurfaceMesh* body_surface) {
  require_input(geometry.cell_centre.size() == static_cast<std::size_t>(topology.n_cells()) &&
                    geometry.face_centre.size() == static_cast<std::size_t>(topology.n_faces()),
                "grid '" + name + "': geometry does not match the topology (compute_geometry it)");
  OversetGrid grid;
  grid.name = std::move(name);
  grid.topology = &topology;
  grid.geometry = &geometry;
  grid.locator = std::make_shared<CellLocator>(topology, geometry);
  if (body_surface)
    grid.body = std::make_shared<BodySolid>(*body_surface);
  return grid;
}

}  // namespace oversea
