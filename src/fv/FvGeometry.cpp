#include "fv/FvGeometry.hpp"

#include <cmath>

namespace oversea {

FvGeometry make_fv_geometry(const LocalMesh& mesh) {
  const MeshTopology& t = mesh.topology;
  const MeshGeometry& g = mesh.geometry;
  FvGeometry fv;
  fv.n_owned_cells = t.n_owned_cells;
  fv.n_cells = t.n_cells();
  fv.n_internal_faces = t.n_internal_faces();
  fv.n_faces = t.n_faces();
  fv.owner = t.owner;
  fv.neighbour = t.neighbour;
  fv.area = g.face_area;
  fv.face_centre = g.face_centre;
  fv.cell_centre = g.cell_centre;
  fv.volume = g.cell_volume;
  fv.patches = t.patches;
  fv.area_magnitude.resize(fv.n_faces);
  fv.weight.resize(fv.n_faces, 1.0);
  fv.delta.resize(fv.n_faces);
  fv.diffusion_coefficient.resize(fv.n_faces);
  fv.non_orthogonal.resize(fv.n_faces);
  for (Index f = 0; f < fv.n_faces; ++f) {
    const Vec3& s = fv.area[f];
    fv.area_magnitude[f] = s.norm();
    const Vec3 n = s / fv.area_magnitude[f];
    const Vec3& cp = fv.cell_centre[fv.owner[f]];
    Vec3 d;
    if (f < fv.n_internal_faces) {
      const Vec3& cn = fv.cell_centre[fv.neighbour[f]];
      d = cn - cp;
      const Real dp = std::abs(n.dot(fv.face_centre[f] - cp));
      const Real dn = std::abs(n.dot(cn - fv.face_centre[f]));
      fv.weight[f] = dp + dn > 0 ? dn / (dp + dn) : 0.5;
    } else {
      d = fv.face_centre[f] - cp;
    }
    fv.delta[f] = d;
    // Over-relaxed: Δ = d (S·S)/(d·S), so |Δ|/|d| = (S·S)/(d·S).
    const Real ds = d.dot(s);
    fv.diffusion_coefficient[f] = s.dot(s) / ds;
    fv.non_orthogonal[f] = s - d * (s.dot(s) / ds);
  }
  return fv;
}

}  // namespace oversea
