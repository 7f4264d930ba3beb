#include "mesh/MeshBuilder.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "core/Error.hpp"
#include "mesh/MeshGeometry.hpp"

namespace oversea {
namespace {

// A face of a cell before matching: its vertex loop (outward from `cell`).
struct CellFace {
  Index cell;
  std::vector<Index> loop;
};

// Key that identifies a face independently of orientation and start vertex.
std::vector<Index> face_key(std::span<const Index> loop) {
  std::vector<Index> key(loop.begin(), loop.end());
  std::sort(key.begin(), key.end());
  return key;
}

struct KeyHash {
  std::size_t operator()(const std::vector<Index>& key) const {
    std::size_t h = key.size();
    for (Index v : key)
      h ^= static_cast<std::size_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};

std::string describe_loop(std::span<const Index> loop, const std::vector<Vec3>& points) {
  std::ostringstream out;
  Vec3 c = Vec3::Zero();
  for (Index v : loop)
    c += points[v];
  c /= static_cast<Real>(loop.size());
  out << "face with vertices (";
  for (std::size_t i = 0; i < loop.size(); ++i)
    out << (i ? " " : "") << loop[i];
  out << ") centred at (" << c.x() << ", " << c.y() << ", " << c.z() << ")";
  return out.str();
}

}  // namespace

Index MeshBuilder::add_point(const Vec3& p) {
  m_points.push_back(p);
  return static_cast<Index>(m_points.size() - 1);
}

Index MeshBuilder::add_cell(CellShape shape, std::span<const Index> vertices) {
  if (shape == CellShape::polyhedron) {
    throw std::logic_error("MeshBuilder::add_cell: use add_polyhedron for polyhedra");
  }
  if (static_cast<int>(vertices.size()) != vertex_count(shape)) {
    throw std::logic_error("MeshBuilder::add_cell: wrong vertex count for a " +
                           std::string(to_string(shape)));
  }
  m_shapes.push_back(shape);
  m_cell_vertices.insert(m_cell_vertices.end(), vertices.begin(), vertices.end());
  m_cell_vertex_offsets.push_back(static_cast<Index>(m_cell_vertices.size()));
  return static_cast<Index>(m_shapes.size() - 1);
}

Index MeshBuilder::add_polyhedron(const std::vector<std::vector<Index>>& faces) {
  const Index cell = static_cast<Index>(m_shapes.size());
  std::vector<Index> distinct;
  for (const auto& f : faces)
    distinct.insert(distinct.end(), f.begin(), f.end());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  m_shapes.push_back(CellShape::polyhedron);
  m_cell_vertices.insert(m_cell_vertices.end(), distinct.begin(), distinct.end());
  m_cell_vertex_offsets.push_back(static_cast<Index>(m_cell_vertices.size()));
  m_polyhedron_faces[cell] = faces;
  return cell;
}

int MeshBuilder::patch_index(const std::string& patch) {
  auto it = std::find(m_patch_names.begin(), m_patch_names.end(), patch);
  if (it != m_patch_names.end())
    return static_cast<int>(it - m_patch_names.begin());
  m_patch_names.push_back(patch);
  return static_cast<int>(m_patch_names.size() - 1);
}

void MeshBuilder::declare_patch(const std::string& patch) {
  patch_index(patch);
}

void MeshBuilder::add_boundary_face(std::span<const Index> vertices, const std::string& patch) {
  m_boundary_faces.emplace_back(vertices.begin(), vertices.end());
  m_boundary_patch.push_back(patch_index(patch));
}

MeshTopology MeshBuilder::build(const std::string& grid_name) const {
  const Index n_cells = static_cast<Index>(m_shapes.size());
  const std::string where = "grid '" + grid_name + "': ";

  // Collect every cell face, outward from its cell.
  std::vector<CellFace> faces;
  for (Index c = 0; c < n_cells; ++c) {
    const Index* v = m_cell_vertices.data() + m_cell_vertex_offsets[c];
    if (m_shapes[c] == CellShape::polyhedron) {
      const auto& poly = m_polyhedron_faces.at(c);
      // Orient each face outward from the cell's vertex average.
      Vec3 centre = Vec3::Zero();
      const Index nv = m_cell_vertex_offsets[c + 1] - m_cell_vertex_offsets[c];
      for (Index i = 0; i < nv; ++i)
        centre += m_points[v[i]];
      centre /= static_cast<Real>(nv);
      for (auto loop : poly) {
        std::vector<Vec3> pts;
        for (Index p : loop)
          pts.push_back(m_points[p]);
        Vec3 area, fc;
        polygon_area_centre(pts, area, fc);
        if (area.dot(fc - centre) < 0)
          std::reverse(loop.begin(), loop.end());
        faces.push_back({c, std::move(loop)});
      }
    } else {
      for (const auto& lf : local_faces(m_shapes[c])) {
        std::vector<Index> loop;
        loop.reserve(lf.size());
        for (int i : lf)
          loop.push_back(v[i]);
        faces.push_back({c, std::move(loop)});
      }
    }
  }

  // Match faces by vertex set: two cells share a face, one cell plus a declared
  // boundary face make a boundary face.
  std::unordered_map<std::vector<Index>, std::vector<Index>, KeyHash> by_key;
  by_key.reserve(faces.size());
  for (Index i = 0; i < static_cast<Index>(faces.size()); ++i) {
    by_key[face_key(faces[i].loop)].push_back(i);
  }

  struct Internal {
    Index owner, neighbour, face;  // face: index into `faces` (loop outward from owner)
  };
  std::vector<Internal> internal;
  std::vector<std::vector<Index>> boundary_by_patch(m_patch_names.size());
  std::vector<bool> boundary_claimed(faces.size(), false);

  for (std::size_t b = 0; b < m_boundary_faces.size(); ++b) {
    auto it = by_key.find(face_key(m_boundary_faces[b]));
    if (it == by_key.end() || it->second.size() != 1) {
      throw InputError(where + "boundary " + describe_loop(m_boundary_faces[b], m_points) +
                       " of patch '" + m_patch_names[m_boundary_patch[b]] +
                       "' does not match exactly one cell face");
    }
    const Index cf = it->second.front();
    if (boundary_claimed[cf]) {
      throw InputError(where + "boundary " + describe_loop(m_boundary_faces[b], m_points) +
                       " is declared twice");
    }
    boundary_claimed[cf] = true;
    boundary_by_patch[m_boundary_patch[b]].push_back(cf);
  }

  for (const auto& [key, list] : by_key) {
    if (list.size() > 2) {
      throw InputError(where + describe_loop(faces[list[0]].loop, m_points) + " is shared by " +
                       std::to_string(list.size()) + " cells (at most 2 allowed)");
    }
    if (list.size() == 2) {
      Index a = list[0], b = list[1];
      if (faces[a].cell == faces[b].cell) {
        throw InputError(where + "cell " + std::to_string(faces[a].cell) + " has the " +
                         describe_loop(faces[a].loop, m_points) + " twice");
      }
      if (faces[a].cell > faces[b].cell)
        std::swap(a, b);
      internal.push_back({faces[a].cell, faces[b].cell, a});
    } else if (!boundary_claimed[list[0]]) {
      throw InputError(
          where + "cell " + std::to_string(faces[list[0]].cell) + " has a " +
          describe_loop(faces[list[0]].loop, m_points) +
          " that is neither shared with another cell nor on a declared boundary patch");
    }
  }

  std::sort(internal.begin(), internal.end(), [](const Internal& x, const Internal& y) {
    return x.owner != y.owner ? x.owner < y.owner : x.neighbour < y.neighbour;
  });

  MeshTopology t;
  t.points = m_points;
  t.cell_shapes = m_shapes;
  t.cell_vertex_offsets = m_cell_vertex_offsets;
  t.cell_vertices = m_cell_vertices;
  t.face_vertex_offsets.push_back(0);
  auto push_face = [&](const std::vector<Index>& loop, Index owner) {
    t.face_vertices.insert(t.face_vertices.end(), loop.begin(), loop.end());
    t.face_vertex_offsets.push_back(static_cast<Index>(t.face_vertices.size()));
    t.owner.push_back(owner);
  };
  for (const auto& f : internal) {
    push_face(faces[f.face].loop, f.owner);
    t.neighbour.push_back(f.neighbour);
  }
  for (std::size_t p = 0; p < m_patch_names.size(); ++p) {
    // Keep boundary faces of a patch in cell order for locality.
    auto& list = boundary_by_patch[p];
    std::sort(list.begin(), list.end());
    Patch patch{m_patch_names[p], t.n_faces(), static_cast<Index>(list.size())};
    for (Index cf : list)
      push_face(faces[cf].loop, faces[cf].cell);
    t.patches.push_back(patch);
  }

  build_cell_faces(t);

  t.n_owned_cells = n_cells;
  t.cell_global_ids.resize(n_cells);
  std::iota(t.cell_global_ids.begin(), t.cell_global_ids.end(), GlobalIndex{0});
  return t;
}

}  // namespace oversea
