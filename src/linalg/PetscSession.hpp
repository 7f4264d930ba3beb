#pragma once
// PETSc lifetime and error discipline: every PETSc call goes through
// petsc_check, which turns an error code into an exception (STYLE.md §12).

#include <petscsys.h>

#include <string>
#include <vector>

namespace oversea {

/// Initialises PETSc (after MPI) when constructed and finalises it when
/// destroyed. One per process, in main() or a test main.
class PetscSession {
 public:
  /// `options` are PETSc command-line style options ("-ksp_type", "cg", ...)
  /// added to the options database before anything is created.
  explicit PetscSession(const std::vector<std::string>& options = {});
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  bool m_owns = false;
};

/// Throws oversea::NumericalError naming `what` and PETSc's own message when
/// `code` is not zero.
void petsc_check(PetscErrorCode code, const char* what);

/// PETSc version this build is linked with, e.g. "3.18.5".
std::string petsc_version();

/// True when PETSc was built with hypre, so `-pc_type hypre -pc_hypre_type
/// boomeramg` is available.
bool petsc_has_hypre();

}  // namespace oversea
