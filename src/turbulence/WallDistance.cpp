#include "turbulence/WallDistance.hpp"

#include "assembly/SurfaceDistance.hpp"

namespace oversea {

std::vector<Real> wall_distance(const MeshTopology& topology, const std::vector<Vec3>& points,
                                const FvGeometry& geometry, const std::vector<Index>& wall_patches,
                                const Communicator& comm) {
  // Each face as a fan of triangles about its vertex average (exact for the
  // planar quads of structured grids, and a consistent surface otherwise).
  std::vector<double> mine;
  for (const Index p : wall_patches) {
    const Patch& patch = topology.patches[p];
    for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f) {
      if (topology.owner[f] >= topology.n_owned_cells)
        continue;
      const Index begin = topology.face_vertex_offsets[f],
                  end = topology.face_vertex_offsets[f + 1];
      Vec3 sum = Vec3::Zero();
      for (Index k = begin; k < end; ++k)
        sum += points[topology.face_vertices[k]];
      const Vec3 centre = sum / static_cast<Real>(end - begin);
      for (Index k = begin; k < end; ++k) {
        const Vec3& a = points[topology.face_vertices[k]];
        const Vec3& b = points[topology.face_vertices[k + 1 < end ? k + 1 : begin]];
        for (const Vec3* v : {&centre, &a, &b})
          mine.insert(mine.end(), {v->x(), v->y(), v->z()});
      }
    }
  }
  const std::vector<double> all = comm.gather_all(mine);
  std::vector<Vec3> corners(all.size() / 3);
  for (std::size_t k = 0; k < corners.size(); ++k)
    corners[k] = Vec3(all[3 * k], all[3 * k + 1], all[3 * k + 2]);
  const SurfaceDistance surface(corners);
  std::vector<Real> d(static_cast<std::size_t>(geometry.n_cells));
  for (Index c = 0; c < geometry.n_cells; ++c)
    d[c] = surface.distance(geometry.cell_centre[c]);
  return d;
}

}  // namespace oversea
