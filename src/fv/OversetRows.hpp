#pragma once
// Overset coupling of one rank's cells in the discrete equations: the status
// of each cell and, for each receptor, its donors and weights in local cell
// indices. Every linear system imposes it implicitly:
//
//   receptor r:  x_r − Σ_k w_k x_{d_k} = 0     (its face couplings dropped)
//   hole h:      x_h = current value           (kept, out of the flow)
//
// so no value is exchanged between separate solves (DESIGN.md).

#include <cstdint>
#include <vector>

#include "linalg/FaceMatrix.hpp"

namespace oversea {

/// What a cell is in the overset system (assembly's CellStatus, minus
/// orphans, which the caller turns into holes or receptors).
enum class OversetRole : std::int8_t { field = 0, receptor = 1, hole = 2 };

/// Roles and stencils on one rank; empty when the case is not overset.
struct OversetRows {
  std::vector<OversetRole> role;        ///< per local cell (owned and ghost)
  std::vector<Index> receptors;         ///< owned local receptor cells
  std::vector<Index> donor_offsets{0};  ///< CSR over receptors
  std::vector<Index> donors;            ///< local cells (owned or ghost)
  std::vector<Real> weights;            ///< aligned with donors; Σ = 1 per receptor
  /// Per local cell, the component grid it belongs to (0 … n_zones − 1):
  /// each grid's field cells must balance their mass on their own.
  std::vector<std::int32_t> zone;
  std::int32_t n_zones = 1;

  /// Per local cell, 1 for a field cell another grid's field cell outranks
  /// (assembly's OversetConnectivity::outranked); empty means none.
  std::vector<char> outranked;

  bool empty() const { return receptors.empty() && role.empty(); }
  bool is_field(Index c) const { return role.empty() || role[c] == OversetRole::field; }
  /// Whether cell c's values are the solution at its point: a field cell no
  /// other grid outranks. Forces integrate the walls of these cells only, so
  /// a wall two grids share counts once; probes sample them.
  bool is_best_field(Index c) const { return is_field(c) && (outranked.empty() || !outranked[c]); }
};

/// iblank of the first `n` local cells, as `oversea mesh` writes it: 1
/// field, −1 receptor, 0 hole (orphans are holes here).
std::vector<int> iblank_of(const OversetRows& rows, Index n);

/// The extra couplings the rows add to a matrix's pattern (value 0).
std::vector<ExtraCoupling> overset_pattern(const OversetRows& rows);

/// Replaces the rows of receptors and holes of `m` (for owned cells):
/// receptors by the interpolation row, holes by x = x_current. Each row is
/// scaled by the magnitude of the diagonal it replaces, so the system keeps
/// the scale of its neighbours (Krylov residuals and AMG strength of
/// connection would otherwise see rows a thousand times off).
void impose_overset_rows(const OversetRows& rows, const std::vector<Real>& x_current, Index n_owned,
                         Index n_internal_faces, const std::vector<Index>& owner,
                         const std::vector<Index>& neighbour, FaceMatrix& m);

/// Sets every receptor value to its donors' interpolation (explicitly, for
/// fields corrected outside a linear solve).
void interpolate_receptors(const OversetRows& rows, std::vector<Real>& x);
/// Sets the value of each receptor r with selected[r] set to its donors'
/// interpolation, in the order of `rows` (cells given values before they
/// join a system: newly uncovered holes).
void interpolate_selected(const OversetRows& rows, const std::vector<char>& selected,
                          std::vector<Real>& x);
/// The same for a vector per cell (gradients: a receptor's own stencil
/// reaches holes and boundary closures, its donors' does not).
void interpolate_receptors(const OversetRows& rows, std::vector<Vec3>& x);

}  // namespace oversea
