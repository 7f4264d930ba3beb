#include "GridChecks.hpp"

#include <cmath>

namespace oversea::test {

MeshGeometry expect_valid_cells(const MeshTopology& topology) {
  const MeshGeometry geometry = compute_geometry(topology);
  std::vector<Vec3> sum(topology.n_cells(), Vec3::Zero());
  std::vector<Real> magnitude(topology.n_cells(), 0.0);
  for (Index f = 0; f < topology.n_faces(); ++f) {
    sum[topology.owner[f]] += geometry.face_area[f];
    magnitude[topology.owner[f]] += geometry.face_area[f].norm();
    if (f < topology.n_internal_faces()) {
      sum[topology.neighbour[f]] -= geometry.face_area[f];
      magnitude[topology.neighbour[f]] += geometry.face_area[f].norm();
    }
  }
  int reported = 0;
  for (Index c = 0; c < topology.n_cells() && reported < 5; ++c) {
    const bool positive = geometry.cell_volume[c] > 0;
    const bool closed = sum[c].norm() <= 1e-12 * magnitude[c];
    if (!positive || !closed) {
      ++reported;
      ADD_FAILURE() << "cell " << c << " (" << to_string(topology.cell_shapes[c]) << ") at "
                    << geometry.cell_centre[c].transpose() << ": volume " << geometry.cell_volume[c]
                    << ", |sum S_f| / sum |S_f| = " << sum[c].norm() / magnitude[c];
    }
  }
  return geometry;
}

Real total_volume(const MeshGeometry& geometry) {
  Real v = 0;
  for (Real c : geometry.cell_volume)
    v += c;
  return v;
}

Index patch_size(const MeshTopology& topology, const std::string& name) {
  const int p = topology.find_patch(name);
  return p < 0 ? -1 : topology.patches[p].n_faces;
}

void expect_closed_outward(const SurfaceMesh& surface) {
  EXPECT_TRUE(surface.is_closed_and_oriented()) << "surface '" << surface.name << "'";
  EXPECT_GT(surface.enclosed_volume(), 0.0) << "surface '" << surface.name << "'";
}

Real observed_order(Real e_coarse, Real e_fine) {
  return std::log(std::abs(e_coarse) / std::abs(e_fine)) / std::log(2.0);
}

}  // namespace oversea::test
