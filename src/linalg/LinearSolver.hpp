#pragma once
// Krylov solver of one named system ("pressure", "momentum", "k", …) with its
// options, and the local → PETSc → local helper the FV code calls.
//
// Options are checked when the solver is built, so a typo in a case file fails
// at start-up with a message the case reader can prefix with file:line. A
// solver's extra options are in PETSc's options database only while PETSc may
// read them, so two solvers never see each other's settings. Options given to
// PetscSession under a solver's prefix (e.g. "-pressure_ksp_monitor") are
// honoured too, which is meant for debugging.

#include <petscksp.h>

#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/Communicator.hpp"
#include "linalg/FaceMatrix.hpp"
#include "linalg/PetscMatrix.hpp"
#include "linalg/PetscVector.hpp"
#include "mesh/Partition.hpp"

namespace oversea {

/// What a LinearSolver runs. Names are PETSc's (KSPType, PCType, hypre types).
struct LinearSolverOptions {
  std::string ksp_type = "gmres";
  std::string pc_type = "bjacobi";
  std::string hypre_type = "";  ///< with pc_type "hypre": boomeramg, parasails, …
  /// Stop when ‖r‖ ≤ max(relative_tolerance·‖r₀‖, absolute_tolerance), r₀ the
  /// residual of the initial guess, in the KSP's default norm.
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-50;
  /// Relative tolerance of the intermediate solves of a transient step (all
  /// but its last), as OpenFOAM's relTol beside pFinal/UFinal, and of every
  /// pressure solve of a steady run; applied per solve by the flow solver.
  double intermediate_relative_tolerance = 0.01;
  int max_iterations = 1000;
  /// Keep the preconditioner (e.g. the AMG hierarchy) when only the values of
  /// the matrix change; it is rebuilt when the matrix's pattern changes or on
  /// rebuild_preconditioner().
  bool reuse_preconditioner = false;
  /// When true, reaching max_iterations is reported as a non-converged result
  /// instead of a NumericalError (segregated outer iterations often cap inner
  /// solves on purpose). Other divergence always throws.
  bool allow_max_iterations = false;
  /// Build the preconditioner from a copy of the matrix whose rows with
  /// positive off-diagonal entries (overset receptor rows x_r − Σ w·x_d with
  /// negative weights) have those entries dropped and their negative ones
  /// scaled to keep the row sum: an M-matrix, which AMG needs. The Krylov
  /// method still solves the true matrix. Systems with no such row use the
  /// matrix itself.
  bool m_matrix_preconditioner = false;
  /// Further PETSc options without the leading '-' or the solver's prefix,
  /// e.g. {"pc_hypre_boomeramg_strong_threshold", "0.5"}; value "" for flags.
  std::vector<std::pair<std::string, std::string>> extra_options;
  /// Where each option was given ("file:line:col" by key name, "" for the
  /// section itself), so that an option PETSc rejects is reported at its line.
  std::map<std::string, std::string> origins;
};

/// Pressure (and any elliptic, possibly overset) system: GMRES + BoomerAMG.
/// The Laplacian is a symmetric M-matrix, but receptor rows x_r − Σ w·x_d = 0
/// make it non-symmetric, which breaks CG's assumptions; GMRES needs no
/// symmetry and converges monotonically (BiCGStab may stagnate or break down
/// on such rows). BoomerAMG with HMIS coarsening, ext+i interpolation
/// truncated to 4 entries per row and aggressive coarsening on the first
/// level keeps operator complexity low in 3-D and in parallel (hypre's
/// low-complexity advice); strong threshold 0.5 is hypre's advice for 3-D
/// Laplacians. On the 48³ cavity the truncation and aggressive coarsening
/// took 1.5 more iterations per solve but cut the time loop by 45 %.
/// GMRES restarts after 100 iterations, not PETSc's 30: on the overtaking
/// configuration (seven grids) the first step's pressure solves took 3228
/// iterations with 30, 716 with 50 and 314 with 100; PETSc allocates the
/// Krylov vectors as they are needed, so solves converging sooner cost no
/// memory for it.
LinearSolverOptions pressure_defaults();

/// Momentum and turbulence (convection-dominated, diagonally dominant, non-
/// symmetric): BiCGStab + block Jacobi with ILU(0) blocks.
LinearSolverOptions momentum_defaults();

/// Outcome of one solve.
struct LinearSolveResult {
  PetscInt iterations = 0;
  Real initial_residual = 0;  ///< ‖b − A·x₀‖₂ of the initial guess
  Real final_residual = 0;    ///< ‖b − A·x‖₂ of the solution (computed, not estimated)
  bool converged = false;
  std::string reason;  ///< PETSc's converged reason, e.g. "CONVERGED_RTOL", "DIVERGED_ITS"
};

/// A configured KSP for one named system. Must be destroyed before the PetscSession.
class LinearSolver {
 public:
  /// Builds and configures the solver `name` (also its PETSc options prefix,
  /// so letters, digits and '_' only). Throws InputError, with `context`
  /// (e.g. "solvers.pressure") and what PETSc accepts, for an unknown KSP, PC
  /// or hypre type, an out-of-range tolerance or an extra option PETSc rejects.
  /// Collective.
  LinearSolver(const Communicator& comm, const std::string& name,
               const LinearSolverOptions& options, const std::string& context);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Solves A·x = b, starting from the values of x (nonzero initial guess).
  /// Throws NumericalError naming the solver when the KSP diverges (reaching
  /// max_iterations only if allow_max_iterations is false), and InputError
  /// after the first solve if an extra option was never used by PETSc.
  /// Collective.
  LinearSolveResult solve(const PetscMatrix& a, const PetscVector& b, PetscVector& x);
  /// Local → PETSc → local: assembles `system` into `matrix`, solves it from
  /// the owned values of `field` as initial guess, writes the solution into the
  /// owned entries of `field` and refreshes its ghost entries from their
  /// owners, so `field` is valid on all local cells of `mesh` (its size is
  /// mesh.topology.n_cells()). Right-hand side and solution vectors are kept
  /// by the solver between calls (no allocation per solve). Collective.
  LinearSolveResult solve_into_cells(PetscMatrix& matrix, const FaceMatrix& system,
                                     const LocalMesh& mesh, std::span<Real> field);
  /// solve_into_cells for a system of several grids: one FaceMatrix, mesh and
  /// cell field per grid, in the order of the DofNumbering. Collective.
  LinearSolveResult solve_into_cells(PetscMatrix& matrix, std::span<const FaceMatrix> systems,
                                     std::span<const LocalMesh* const> meshes,
                                     std::span<const std::span<Real>> fields);

  /// Makes the next solve rebuild the preconditioner even if it is reused.
  void rebuild_preconditioner() { m_rebuild = true; }

  /// True when the last preconditioner was built from the M-matrix copy
  /// (m_matrix_preconditioner, and some row had positive off-diagonals).
  bool preconditioned_by_m_matrix() const { return m_pc_matrix_differs; }

  /// The solver's name (and options prefix without the trailing '_').
  const std::string& name() const { return m_name; }
  /// The options it was built with.
  const LinearSolverOptions& options() const { return m_options; }
  /// The PETSc solver, for calls this wrapper does not cover (ownership stays here).
  KSP raw() const { return m_ksp; }

 private:
  void configure();
  void check_options_used();
  // Work vector `v` with the layout of `a`'s rows, (re)made only when needed.
  static PetscVector& work_vector(std::optional<PetscVector>& v, const PetscMatrix& a);
  // The matrix the preconditioner is built from: `a`, or m_pc_matrix made
  // from it (m_matrix_preconditioner), refreshed to a's values.
  Mat preconditioning_matrix(Mat a, bool new_pattern);

  Communicator m_comm;
  std::string m_name;
  std::string m_context;
  LinearSolverOptions m_options;
  // extra_options as full PETSc names ("-pressure_pc_…"), values, and whether
  // PETSc has read each one yet.
  std::vector<std::string> m_option_names, m_option_values;
  std::vector<char> m_option_used;
  KSP m_ksp = nullptr;
  PetscObjectId m_matrix_id = 0;  // matrix the preconditioner was built for
  PetscObjectState m_matrix_nonzero_state = -1;
  bool m_rebuild = false;
  bool m_checked_options = false;
  std::optional<PetscVector> m_residual, m_rhs, m_solution;
  Mat m_pc_matrix = nullptr;  // owned; only with m_matrix_preconditioner
  bool m_pc_matrix_differs = false;
};

}  // namespace oversea
