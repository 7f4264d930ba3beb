#include "fv/FvGeometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace oversea {

Vec3 non_orthogonal_part(const Vec3& area, const Vec3& delta) {
  return area - delta * (area.dot(area) / delta.dot(area));
}

namespace {

// A second cell is used only if its face is within about 45° of opposite the
// boundary face, the owner and the second cell lie on the face normal to
// 1/1000 of the centroid's distance, and the second cell's centroid lies
// clearly beyond the owner: closer than 1.5 d_f the quadratic's weights grow
// without bound.
constexpr Real opposite_face_cosine = -0.7;
constexpr Real orthogonality_tolerance = 1e-3;
constexpr Real min_second_position = 1.5;

void find_wall_second_cells(FvGeometry& fv, const MeshTopology& t) {
  const Index n_boundary = fv.n_faces - fv.n_internal_faces;
  fv.wall_second_face.assign(n_boundary, -1);
  fv.wall_second_position.assign(n_boundary, 0.0);
  for (Index f = fv.n_internal_faces; f < fv.n_faces; ++f) {
    const Index p = fv.owner[f];
    const Vec3 n = fv.area[f] / fv.area_magnitude[f];
    const Vec3& d = fv.delta[f];
    const Real tolerance = orthogonality_tolerance * d.norm();
    if ((d - d.dot(n) * n).norm() > tolerance)
      continue;
    Index best = -1;
    Real best_cosine = opposite_face_cosine;
    for (Index k = t.cell_face_offsets[p]; k < t.cell_face_offsets[p + 1]; ++k) {
      const Index g = t.cell_faces[k];
      if (g >= fv.n_internal_faces)
        continue;
      // Outward from p.
      const Vec3 out = (fv.owner[g] == p ? 1.0 : -1.0) * fv.area[g] / fv.area_magnitude[g];
      const Real cosine = out.dot(n);
      if (cosine < best_cosine) {
        best_cosine = cosine;
        best = g;
      }
    }
    if (best < 0)
      continue;
    const Index second = fv.owner[best] == p ? fv.neighbour[best] : fv.owner[best];
    const Real position = (fv.face_centre[f] - fv.cell_centre[second]).dot(d) / d.dot(d);
    const Vec3 off_line = fv.face_centre[f] - position * d - fv.cell_centre[second];
    if (position < min_second_position || off_line.norm() > tolerance)
      continue;
    fv.wall_second_face[fv.boundary_index(f)] = best;
    fv.wall_second_position[fv.boundary_index(f)] = position;
  }
}

}  // namespace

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
    fv.non_orthogonal[f] = non_orthogonal_part(s, d);
  }
  find_wall_second_cells(fv, t);
  return fv;
}

void move_zone_rigidly(FvGeometry& g, const std::vector<std::int32_t>& zone,
                       std::int32_t moving_zone, const RigidTransform& step) {
  if (zone.size() != static_cast<std::size_t>(g.n_cells)) {
    throw std::invalid_argument("move_zone_rigidly: " + std::to_string(zone.size()) +
                                " zone entries for " + std::to_string(g.n_cells) + " cells");
  }
  for (Index c = 0; c < g.n_cells; ++c) {
    if (zone[c] == moving_zone)
      g.cell_centre[c] = step.apply_to_point(g.cell_centre[c]);
  }
  for (Index f = 0; f < g.n_faces; ++f) {
    if (zone[g.owner[f]] != moving_zone)
      continue;
    g.area[f] = step.apply_to_vector(g.area[f]);
    g.face_centre[f] = step.apply_to_point(g.face_centre[f]);
    g.delta[f] = step.apply_to_vector(g.delta[f]);
    g.non_orthogonal[f] = step.apply_to_vector(g.non_orthogonal[f]);
  }
}

}  // namespace oversea
