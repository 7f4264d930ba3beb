#include "mesh/Mesh.hpp"

#include <numeric>

namespace oversea {

int MeshTopology::patch_of_face(Index f) const {
  if (f < n_internal_faces())
    return -1;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (f >= patches[p].first_face && f < patches[p].first_face + patches[p].n_faces) {
      return static_cast<int>(p);
    }
  }
  return -1;
}

int MeshTopology::find_patch(const std::string& name) const {
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (patches[p].name == name)
      return static_cast<int>(p);
  }
  return -1;
}

void build_cell_faces(MeshTopology& t) {
  const Index n_cells = t.n_cells();
  std::vector<Index> count(n_cells + 1, 0);
  for (Index f = 0; f < t.n_faces(); ++f) {
    ++count[t.owner[f] + 1];
    if (f < t.n_internal_faces())
      ++count[t.neighbour[f] + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  t.cell_face_offsets = count;
  t.cell_faces.assign(count.back(), 0);
  std::vector<Index> fill(count.begin(), count.end() - 1);
  for (Index f = 0; f < t.n_faces(); ++f) {
    t.cell_faces[fill[t.owner[f]]++] = f;
    if (f < t.n_internal_faces())
      t.cell_faces[fill[t.neighbour[f]]++] = f;
  }
}

}  // namespace oversea
