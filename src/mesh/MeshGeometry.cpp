#include "mesh/MeshGeometry.hpp"

namespace oversea {

void polygon_area_centre(std::span<const Vec3> loop, Vec3& area, Vec3& centre) {
  const std::size_t n = loop.size();
  if (n == 3) {
    area = 0.5 * (loop[1] - loop[0]).cross(loop[2] - loop[0]);
    centre = (loop[0] + loop[1] + loop[2]) / 3.0;
    return;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : loop)
    mean += p;
  mean /= static_cast<Real>(n);

  // Triangle fan about the vertex average; the centroid is weighted by each
  // triangle's area projected on the face normal, so folded faces stay sane.
  Vec3 sum_area = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    sum_area += 0.5 * (loop[i] - mean).cross(loop[(i + 1) % n] - mean);
  }
  const Real mag = sum_area.norm();
  const Vec3 normal = mag > 0 ? Vec3(sum_area / mag) : Vec3::Zero();
  Vec3 weighted = Vec3::Zero();
  Real weight = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[(i + 1) % n];
    const Real w = 0.5 * (a - mean).cross(b - mean).dot(normal);
    weighted += w * (a + b + mean) / 3.0;
    weight += w;
  }
  area = sum_area;
  centre = std::abs(weight) > 0 ? Vec3(weighted / weight) : mean;
}

MeshGeometry compute_geometry(const MeshTopology& t) {
  MeshGeometry g;
  const Index n_faces = t.n_faces();
  const Index n_cells = t.n_cells();
  g.face_area.resize(n_faces);
  g.face_centre.resize(n_faces);
  std::vector<Vec3> loop;
  for (Index f = 0; f < n_faces; ++f) {
    loop.clear();
    for (Index i = t.face_vertex_offsets[f]; i < t.face_vertex_offsets[f + 1]; ++i) {
      loop.push_back(t.points[t.face_vertices[i]]);
    }
    polygon_area_centre(loop, g.face_area[f], g.face_centre[f]);
  }

  // Pyramids from each face to the average of the cell's face centres.
  g.cell_volume.assign(n_cells, 0.0);
  g.cell_centre.assign(n_cells, Vec3::Zero());
  for (Index c = 0; c < n_cells; ++c) {
    const Index begin = t.cell_face_offsets[c], end = t.cell_face_offsets[c + 1];
    if (begin == end)
      continue;
    Vec3 apex = Vec3::Zero();
    for (Index i = begin; i < end; ++i)
      apex += g.face_centre[t.cell_faces[i]];
    apex /= static_cast<Real>(end - begin);
    Real volume = 0;
    Vec3 moment = Vec3::Zero();
    for (Index i = begin; i < end; ++i) {
      const Index f = t.cell_faces[i];
      const Real sign = t.owner[f] == c ? 1.0 : -1.0;
      const Real pyramid = sign * g.face_area[f].dot(g.face_centre[f] - apex) / 3.0;
      volume += pyramid;
      moment += pyramid * (0.75 * g.face_centre[f] + 0.25 * apex);
    }
    g.cell_volume[c] = volume;
    g.cell_centre[c] = std::abs(volume) > 0 ? Vec3(moment / volume) : apex;
  }
  return g;
}

}  // namespace oversea
