#pragma once
// The flow solver of one component grid with everything it owns: the rank's
// part of the grid, the DOF numbering, the PETSc matrices and Krylov solvers,
// and the PIMPLE solver wired to them.

#include <functional>
#include <memory>

#include "core/Communicator.hpp"
#include "core/Log.hpp"
#include "flow/PimpleSolver.hpp"
#include "linalg/DofNumbering.hpp"
#include "linalg/LinearSolver.hpp"
#include "linalg/PetscMatrix.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"
#include "turbulence/SstModel.hpp"
#include "turbulence/WallDistance.hpp"

namespace oversea {

/// Replaces the case's condition of patch p when it returns non-null
/// (manufactured solutions prescribe the exact velocity everywhere).
using BoundaryOverride =
    std::function<std::unique_ptr<FlowBoundary>(const LocalMesh& mesh, Index patch)>;

/// This rank's part of `grid`, partitioned in its placed (inertial) frame.
LocalMesh partition_grid(const ComponentGrid& grid, const Communicator& comm);

/// One grid's flow, ready to step. Not copyable or movable: the solver keeps
/// references to the mesh and the linear solvers.
class GridFlow {
 public:
  /// Partitions `grid` over the ranks (in its placed frame) and builds the
  /// solvers. Collective. Throws InputError for boundary types the flow cannot use.
  GridFlow(const ComponentGrid& grid, const FlowCase& flow, const Communicator& comm, Log& log,
           const BoundaryOverride& override_boundary = {});
  /// The same on a part made by partition_grid(grid, comm), so that the
  /// caller can free the whole grid's mesh first (only its name, patch
  /// conditions and transform are used).
  GridFlow(const ComponentGrid& grid, LocalMesh local, const FlowCase& flow,
           const Communicator& comm, Log& log, const BoundaryOverride& override_boundary = {},
           OversetRows overset = {});
  GridFlow(const GridFlow&) = delete;
  GridFlow& operator=(const GridFlow&) = delete;

  PimpleSolver& solver() { return *m_solver; }
  const PimpleSolver& solver() const { return *m_solver; }
  /// This rank's part of the grid: topology and halo plan. Its geometry is
  /// released once the solver holds its own (use solver().geometry()).
  const LocalMesh& local() const { return m_local; }
  /// The overset coupling after the grids moved: new matrices with the new
  /// rows' pattern, and PimpleSolver::reconnect (which see). Returns the
  /// cells revived on all ranks. Collective.
  std::int64_t reconnect(OversetRows rows, const OversetRows& uncovered);
  /// New matrices with the pattern of the solver's overset rows as they are
  /// (after read_checkpoint restored the rows of moved grids). Collective.
  void match_overset_pattern();
  /// After the grids moved (PimpleSolver::move_rigidly, a re-assembly):
  /// `displacement[z]` is zone z's (component grid's, or the lone grid's)
  /// displacement from t = 0. The turbulence model gets every cell's
  /// distance to the walls where they now are, and its gradient weights
  /// follow turned cells. Collective (ghosts' distances come from their
  /// ranks). Returns the seconds it took.
  double grids_moved(const std::vector<RigidTransform>& displacement);
  /// The turbulence model, or null for a laminar case.
  const SstModel* turbulence() const { return m_turbulence.get(); }
  SstModel* turbulence() { return m_turbulence.get(); }
  /// Makes the next solve of each system build its preconditioner afresh.
  void rebuild_preconditioners() {
    m_momentum_solver.rebuild_preconditioner();
    m_pressure_solver.rebuild_preconditioner();
  }

 private:
  const Communicator& m_comm;
  LocalMesh m_local;
  DofNumbering m_dofs;
  PetscMatrix m_momentum_matrix, m_pressure_matrix;
  LinearSolver m_momentum_solver, m_pressure_solver;
  std::unique_ptr<PimpleSolver> m_solver;
  std::unique_ptr<SstModel> m_turbulence;
  // The walls of all grids, gathered at t = 0 (null: no wall, or laminar).
  std::unique_ptr<MovingWallDistance> m_walls;
  // The displacements grids_moved() last had (empty: none yet).
  std::vector<RigidTransform> m_displacement;

  void attach_turbulence(const ComponentGrid& grid, const FlowCase& flow,
                         const LinearSolverOptions& options, Log& log);
};

}  // namespace oversea
