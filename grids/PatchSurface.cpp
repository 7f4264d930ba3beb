#include "grids/PatchSurface.hpp"

#include <unordered_map>

namespace oversea {

std::optional<SurfaceMesh> patch_surface(const MeshTopology& topology, const std::string& patch,
                                         const std::string& surface_name) {
  const int index = topology.find_patch(patch);
  if (index < 0)
    return std::nullopt;
  const Patch& p = topology.patches[index];
  SurfaceMesh surface;
  surface.name = surface_name;
  std::unordered_map<Index, Index> point_of;
  auto point = [&](Index v) {
    const auto [it, added] = point_of.emplace(v, static_cast<Index>(surface.points.size()));
    if (added)
      surface.points.push_back(topology.points[v]);
    return it->second;
  };
  for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
    const Index* v = topology.face_vertices.data() + topology.face_vertex_offsets[f];
    // Boundary faces point out of the domain, into the body: reversed.
    for (Index k = 1; k + 1 < topology.face_size(f); ++k)
      surface.triangles.push_back({point(v[0]), point(v[k + 1]), point(v[k])});
  }
  return surface;
}

}  // namespace oversea
