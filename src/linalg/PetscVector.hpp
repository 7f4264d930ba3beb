#pragma once
// A PETSc vector laid out like a DofNumbering: this rank's part holds the owned
// cells of grid 0, then those of grid 1, … (ghost cells live only in the
// callers' cell arrays and are refreshed by exchange_halo).

#include <petscvec.h>

#include <span>
#include <vector>

#include "core/Communicator.hpp"
#include "core/Types.hpp"
#include "linalg/DofNumbering.hpp"

namespace oversea {

/// Owning handle on a parallel Vec with one entry per owned cell of a DofNumbering.
/// Must be destroyed before the PetscSession.
class PetscVector {
 public:
  /// Zero vector over the owned cells of `dofs`. Collective.
  PetscVector(const Communicator& comm, const DofNumbering& dofs);
  ~PetscVector();
  PetscVector(PetscVector&& other) noexcept;
  PetscVector& operator=(PetscVector&& other) noexcept;
  PetscVector(const PetscVector&) = delete;
  PetscVector& operator=(const PetscVector&) = delete;

  /// A new zero vector with the same layout (PETSc's VecDuplicate, values not copied).
  PetscVector duplicate() const;
  /// Copies the values of `other`, which must have the same layout.
  void copy_from(const PetscVector& other);

  /// Sets this rank's entries from the owned values of all grids, concatenated
  /// (exactly n_owned() values, grid 0 first).
  void from_cells(std::span<const Real> owned_values);
  /// Sets grid `grid`'s entries from the first n_owned(grid) values of
  /// `cell_values`; a whole owned+ghost cell field may be passed.
  void from_cells(int grid, std::span<const Real> cell_values);
  /// Writes this rank's entries into `owned_values` (exactly n_owned() values).
  void to_cells(std::span<Real> owned_values) const;
  /// Writes grid `grid`'s entries into the first n_owned(grid) values of
  /// `cell_values`; ghost entries are left for exchange_halo.
  void to_cells(int grid, std::span<Real> cell_values) const;

  /// Sets every entry to `value`.
  void set(Real value);
  /// this += alpha · x.
  void axpy(Real alpha, const PetscVector& x);
  /// Norm over all ranks (NORM_2 by default; NORM_1, NORM_INFINITY). Collective.
  Real norm(NormType type = NORM_2) const;

  /// Entries on this rank.
  PetscInt n_owned() const { return m_row_offset.back(); }
  /// Entries of grid `grid` on this rank.
  PetscInt n_owned(int grid) const { return m_row_offset[grid + 1] - m_row_offset[grid]; }
  /// Entries on all ranks.
  PetscInt n_global() const;
  /// The PETSc vector, for calls this wrapper does not cover (ownership stays here).
  Vec raw() const { return m_vec; }

 private:
  friend class PetscMatrix;
  PetscVector(Vec vec, std::vector<PetscInt> row_offsets);
  void check_same_layout(const PetscVector& other, const char* what) const;

  Vec m_vec = nullptr;
  std::vector<PetscInt> m_row_offset;  // DofNumbering::row_offsets()
};

}  // namespace oversea
