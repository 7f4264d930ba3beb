#pragma once
// What the finite-volume operators need of a mesh, precomputed once per grid
// placement: face addressing, area vectors, interpolation weights, and the
// over-relaxed split of each area vector into an orthogonal part along the
// centroid line and a non-orthogonal remainder (Jasak 1996, §3.3.1.3).

#include <cstdint>
#include <vector>

#include "mesh/Partition.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {

/// Face-based geometry of one rank's part of a grid (owned + ghost cells).
struct FvGeometry {
  Index n_owned_cells = 0;
  Index n_cells = 0;
  Index n_internal_faces = 0;
  Index n_faces = 0;
  std::vector<Index> owner, neighbour;  ///< neighbour for internal faces only
  std::vector<Vec3> area;               ///< S_f, owner → neighbour (outward on boundaries)
  std::vector<Real> area_magnitude;     ///< |S_f|
  std::vector<Vec3> face_centre;
  std::vector<Vec3> cell_centre;
  std::vector<Real> volume;
  /// Linear-interpolation weight of the owner: φ_f = w φ_P + (1 − w) φ_N, from
  /// the distances of the centroids to the face plane.
  std::vector<Real> weight;
  /// d_f = C_N − C_P on internal faces, C_f − C_P on boundary faces.
  std::vector<Vec3> delta;
  /// |Δ_f| / |d_f| with Δ_f = d_f (S_f·S_f)/(d_f·S_f): the implicit diffusion
  /// coefficient per unit diffusivity (over-relaxed decomposition).
  std::vector<Real> diffusion_coefficient;
  /// k_f = S_f − Δ_f: the non-orthogonal part, treated explicitly.
  std::vector<Vec3> non_orthogonal;
  /// Per boundary face b (boundary_index) of an orthogonal boundary cell:
  /// the owner's internal face opposite f, across which lies the second cell
  /// N off the wall (wall_second_cell), for a one-sided second-order
  /// derivative at the face (wall_difference); −1 where there is none. N's centroid lies on the
  /// line x_f + s d_f at s = −wall_second_position (> 1; the owner is at s = −1). Orthogonal means
  /// d_f along the face normal and N on the line, both to 1/1000 of |d_f|: on sheared wall cells
  /// the second-order derivative left the pressure first order next to the wall
  /// (mms-steady-skewed), which the two-point difference does not.
  std::vector<Index> wall_second_face;
  std::vector<Real> wall_second_position;
  /// First boundary face of each patch and its size, as in the topology.
  std::vector<Patch> patches;

  /// Boundary face index b ∈ [0, n_faces − n_internal_faces) of face f.
  Index boundary_index(Index f) const { return f - n_internal_faces; }
  /// The second cell N off boundary face b (across wall_second_face), or −1.
  Index wall_second_cell(Index b) const {
    const Index g = wall_second_face.empty() ? -1 : wall_second_face[b];
    if (g < 0)
      return -1;
    return owner[g] == owner[n_internal_faces + b] ? neighbour[g] : owner[g];
  }
};

/// k = S − d (S·S)/(d·S) of a face of area vector S whose centroid-to-centroid
/// (or centroid-to-face) vector is d: the over-relaxed non-orthogonal part,
/// which lies in the face (k·S = 0).
Vec3 non_orthogonal_part(const Vec3& area, const Vec3& delta);

/// Builds the FV geometry from a local mesh (geometry already in the frame the
/// flow is solved in).
FvGeometry make_fv_geometry(const LocalMesh& mesh);

/// Moves the cells of one component grid of a composite mesh rigidly by
/// `step` (applied to their current placement): centroids and face centres
/// as points, area vectors, d_f and k_f as vectors. Magnitudes, weights,
/// volumes and diffusion coefficients are invariant and kept, so this equals
/// make_fv_geometry of the moved mesh to round-off without recomputing it.
/// A face moves with its owner; no face joins two component grids.
/// `zone` has one entry per local cell (OversetRows::zone). Throws
/// std::invalid_argument on a size mismatch.
void move_zone_rigidly(FvGeometry& geometry, const std::vector<std::int32_t>& zone,
                       std::int32_t moving_zone, const RigidTransform& step);

}  // namespace oversea
