#pragma once
// The discrete equation of one scalar (or one velocity component) on one rank's
// part of the grids, in face addressing (OpenFOAM's lduMatrix): for every owned
// cell P
//
//   diagonal[P]·x_P + Σ_{internal faces f of P} coeff_f·x_N(f) + Σ_extra a·x_j = source[P]
//
// where coeff_f is upper[f] when P is the face's owner (N = neighbour) and
// lower[f] when P is its neighbour (N = owner). Faces whose neighbour is a ghost
// cell contribute only to the owner's row (lower[f] is ignored there). Extra
// couplings are entries of a row to any cell, local or ghost, of any grid:
// overset receptor rows (x_r − Σ w·x_donor = 0) arrive through them.
//
// fv fills it; linalg turns it into a PETSc system. Sizes: diagonal and source
// n_owned_cells, upper and lower n_internal_faces of the LocalMesh.

#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// One off-diagonal entry outside the face graph: row `row` (an owned cell)
/// couples to local cell `column` (owned or ghost) with `value`.
struct ExtraCoupling {
  Index row = 0;
  Index column = 0;
  Real value = 0;
};

/// Coefficients of one linear system in face addressing.
struct FaceMatrix {
  std::vector<Real> diagonal;
  std::vector<Real> upper;   ///< per internal face: coefficient of x_neighbour in the owner's row
  std::vector<Real> lower;   ///< per internal face: coefficient of x_owner in the neighbour's row
  std::vector<Real> source;  ///< right-hand side
  std::vector<ExtraCoupling> extra;

  /// Zeroed coefficients for a mesh with these sizes.
  FaceMatrix(Index n_owned_cells, Index n_internal_faces)
      : diagonal(n_owned_cells, 0.0),
        upper(n_internal_faces, 0.0),
        lower(n_internal_faces, 0.0),
        source(n_owned_cells, 0.0) {}
  FaceMatrix() = default;
};

}  // namespace oversea
