#include "mesh/MeshCombination.hpp"

#include <stdexcept>

namespace oversea {

CombinedMesh combine_meshes(const std::vector<MeshPart>& parts) {
  CombinedMesh out;
  MeshTopology& t = out.topology;
  MeshGeometry& g = out.geometry;
  Index n_cells = 0, n_internal = 0, n_points = 0, n_boundary = 0;
  for (const MeshPart& p : parts) {
    const MeshTopology& m = *p.topology;
    if (m.n_owned_cells != m.n_cells())
      throw std::invalid_argument("combine_meshes: part '" + p.prefix + "' is a partial mesh");
    if (static_cast<Index>(p.geometry->cell_centre.size()) != m.n_cells() ||
        static_cast<Index>(p.geometry->face_area.size()) != m.n_faces() ||
        static_cast<Index>(p.points->size()) != m.n_points())
      throw std::invalid_argument("combine_meshes: part '" + p.prefix +
                                  "': geometry or points of another size");
    out.cell_offset.push_back(n_cells);
    out.patch_offset.push_back(static_cast<Index>(t.patches.size()));
    n_cells += m.n_cells();
    n_internal += m.n_internal_faces();
    n_points += m.n_points();
    n_boundary += m.n_faces() - m.n_internal_faces();
    for (const Patch& patch : m.patches)
      t.patches.push_back({p.prefix + "/" + patch.name, 0, patch.n_faces});
  }
  out.cell_offset.push_back(n_cells);
  out.patch_offset.push_back(static_cast<Index>(t.patches.size()));
  const Index n_faces = n_internal + n_boundary;

  // Where every face of every part goes.
  std::vector<std::vector<Index>> face_to(parts.size());
  Index next_internal = 0, next_boundary = n_internal;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const MeshTopology& m = *parts[k].topology;
    face_to[k].resize(m.n_faces());
    for (Index f = 0; f < m.n_internal_faces(); ++f)
      face_to[k][f] = next_internal++;
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const MeshTopology& m = *parts[k].topology;
    for (std::size_t pi = 0; pi < m.patches.size(); ++pi) {
      const Patch& patch = m.patches[pi];
      t.patches[out.patch_offset[k] + pi].first_face = next_boundary;
      for (Index f = patch.first_face; f < patch.first_face + patch.n_faces; ++f)
        face_to[k][f] = next_boundary++;
    }
  }

  t.points.reserve(n_points);
  t.owner.assign(n_faces, 0);
  t.neighbour.assign(n_internal, 0);
  std::vector<std::vector<Index>> face_vertices(n_faces);
  g.face_area.resize(n_faces);
  g.face_centre.resize(n_faces);
  g.cell_centre.reserve(n_cells);
  g.cell_volume.reserve(n_cells);
  t.cell_vertex_offsets.push_back(0);
  Index point_offset = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const MeshTopology& m = *parts[k].topology;
    const MeshGeometry& mg = *parts[k].geometry;
    const Index cell_offset = out.cell_offset[k];
    t.points.insert(t.points.end(), parts[k].points->begin(), parts[k].points->end());
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Index to = face_to[k][f];
      t.owner[to] = m.owner[f] + cell_offset;
      if (f < m.n_internal_faces())
        t.neighbour[to] = m.neighbour[f] + cell_offset;
      for (Index v = m.face_vertex_offsets[f]; v < m.face_vertex_offsets[f + 1]; ++v)
        face_vertices[to].push_back(m.face_vertices[v] + point_offset);
      g.face_area[to] = mg.face_area[f];
      g.face_centre[to] = mg.face_centre[f];
    }
    for (Index c = 0; c < m.n_cells(); ++c) {
      t.cell_shapes.push_back(m.cell_shapes[c]);
      for (Index v = m.cell_vertex_offsets[c]; v < m.cell_vertex_offsets[c + 1]; ++v)
        t.cell_vertices.push_back(m.cell_vertices[v] + point_offset);
      t.cell_vertex_offsets.push_back(static_cast<Index>(t.cell_vertices.size()));
      g.cell_centre.push_back(mg.cell_centre[c]);
      g.cell_volume.push_back(mg.cell_volume[c]);
    }
    point_offset += m.n_points();
  }
  t.face_vertex_offsets.reserve(n_faces + 1);
  t.face_vertex_offsets.push_back(0);
  for (const auto& fv : face_vertices) {
    t.face_vertices.insert(t.face_vertices.end(), fv.begin(), fv.end());
    t.face_vertex_offsets.push_back(static_cast<Index>(t.face_vertices.size()));
  }
  t.n_owned_cells = n_cells;
  t.cell_global_ids.resize(n_cells);
  for (Index c = 0; c < n_cells; ++c)
    t.cell_global_ids[c] = c;
  build_cell_faces(t);
  return out;
}

}  // namespace oversea
