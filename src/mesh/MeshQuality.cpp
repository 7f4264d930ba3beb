#include "mesh/MeshQuality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {
namespace {
Real angle_deg(const Vec3& a, const Vec3& b) {
  const Real denom = a.norm() * b.norm();
  if (denom <= 0)
    return 90.0;
  const Real c = std::clamp(a.dot(b) / denom, -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}
}  // namespace

CellQuality cell_quality(const MeshTopology& t, const MeshGeometry& g) {
  const Index n = t.n_cells();
  CellQuality q;
  q.non_orthogonality_deg.assign(n, 0.0);
  q.skewness.assign(n, 0.0);
  q.aspect_ratio.assign(n, 1.0);
  q.closedness.assign(n, 0.0);
  for (Index f = 0; f < t.n_faces(); ++f) {
    const Index o = t.owner[f];
    const Vec3& s = g.face_area[f];
    if (f < t.n_internal_faces()) {
      const Index nb = t.neighbour[f];
      const Vec3 d = g.cell_centre[nb] - g.cell_centre[o];
      const Real angle = angle_deg(d, s);
      const Real ds = d.dot(s);
      Real skew = 0;
      if (std::abs(ds) > 0) {
        const Vec3 crossing =
            g.cell_centre[o] + d * ((g.face_centre[f] - g.cell_centre[o]).dot(s) / ds);
        skew = (g.face_centre[f] - crossing).norm() / d.norm();
      }
      for (Index c : {o, nb}) {
        q.non_orthogonality_deg[c] = std::max(q.non_orthogonality_deg[c], angle);
        q.skewness[c] = std::max(q.skewness[c], skew);
      }
    } else {
      const Real angle = angle_deg(g.face_centre[f] - g.cell_centre[o], s);
      q.non_orthogonality_deg[o] = std::max(q.non_orthogonality_deg[o], angle);
    }
  }
  for (Index c = 0; c < n; ++c) {
    Vec3 sum = Vec3::Zero();
    Real mag = 0;
    Real d_min = std::numeric_limits<Real>::max(), d_max = 0;
    for (Index i = t.cell_face_offsets[c]; i < t.cell_face_offsets[c + 1]; ++i) {
      const Index f = t.cell_faces[i];
      sum += (t.owner[f] == c ? 1.0 : -1.0) * g.face_area[f];
      mag += g.face_area[f].norm();
      const Real d = (g.face_centre[f] - g.cell_centre[c]).norm();
      d_min = std::min(d_min, d);
      d_max = std::max(d_max, d);
    }
    q.closedness[c] = mag > 0 ? sum.norm() / mag : 1.0;
    q.aspect_ratio[c] = d_min > 0 ? d_max / d_min : std::numeric_limits<Real>::infinity();
  }
  return q;
}

MeshQualityStats quality_stats(const MeshTopology& t, const MeshGeometry& g, const CellQuality& q) {
  MeshQualityStats s;
  s.n_cells = t.n_owned_cells;
  s.n_faces = t.n_faces();
  s.n_internal_faces = t.n_internal_faces();
  if (s.n_cells == 0)
    return s;
  s.min_volume = std::numeric_limits<Real>::max();
  s.max_volume = -std::numeric_limits<Real>::max();
  Real worst_ortho = -1, worst_closed = -1;
  for (Index c = 0; c < t.n_owned_cells; ++c) {
    const Real v = g.cell_volume[c];
    s.total_volume += v;
    if (v < s.min_volume) {
      s.min_volume = v;
      s.worst_volume_cell = c;
    }
    s.max_volume = std::max(s.max_volume, v);
    if (q.non_orthogonality_deg[c] > worst_ortho) {
      worst_ortho = q.non_orthogonality_deg[c];
      s.worst_non_orthogonality_cell = c;
    }
    s.mean_non_orthogonality_deg += q.non_orthogonality_deg[c];
    s.max_skewness = std::max(s.max_skewness, q.skewness[c]);
    s.max_aspect_ratio = std::max(s.max_aspect_ratio, q.aspect_ratio[c]);
    if (q.closedness[c] > worst_closed) {
      worst_closed = q.closedness[c];
      s.worst_closedness_cell = c;
    }
  }
  s.max_non_orthogonality_deg = worst_ortho;
  s.max_closedness = worst_closed;
  s.mean_non_orthogonality_deg /= static_cast<Real>(s.n_cells);
  return s;
}

void check_mesh(const std::string& grid_name, const MeshTopology& t, const MeshGeometry& g,
                const CellQuality& q, Real closedness_tolerance) {
  auto fail = [&](Index c, const std::string& what) {
    std::ostringstream out;
    const Vec3& x = g.cell_centre[c];
    out << "grid '" << grid_name << "': cell " << t.cell_global_ids[c] << " (a "
        << to_string(t.cell_shapes[c]) << " at (" << x.x() << ", " << x.y() << ", " << x.z()
        << ")) " << what;
    throw InputError(out.str());
  };
  for (Index c = 0; c < t.n_owned_cells; ++c) {
    if (!(g.cell_volume[c] > 0)) {
      fail(c, "has non-positive volume " + std::to_string(g.cell_volume[c]) +
                  " m^3; expected > 0 (inverted or degenerate cell)");
    }
    if (!(q.closedness[c] <= closedness_tolerance)) {
      fail(c, "is not closed: |sum of face area vectors| / sum of face areas = " +
                  std::to_string(q.closedness[c]) +
                  "; expected <= " + std::to_string(closedness_tolerance));
    }
  }
}

}  // namespace oversea
