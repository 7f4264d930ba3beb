#pragma once
// Segregated incompressible Navier–Stokes on one rank's part of a grid:
// momentum predictor, pressure correction(s) with Rhie–Chow face fluxes, in
// SIMPLE (steady) or PIMPLE (transient, BDF2 or Euler) form.
//
// Rhie–Chow: the face flux is the interpolated H/A velocity minus the face
// pressure gradient times the interpolated V/A, so pressure checkerboards are
// coupled through compact face differences. Two corrections make the converged
// flux independent of the numerics: a time-step term (the old flux minus the
// interpolated old velocity, as OpenFOAM's ddtCorr) and, for under-relaxed
// SIMPLE, Majumdar's (1988) relaxation term.

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "core/BinaryStream.hpp"
#include "core/Communicator.hpp"
#include "flow/FlowBoundary.hpp"
#include "flow/PimpleOptions.hpp"
#include "fv/FringeBalance.hpp"
#include "fv/OversetRows.hpp"
#include "mesh/Partition.hpp"

namespace oversea {

/// What one linear solve reports.
struct LinearSolveReport {
  int iterations = 0;
  Real initial_residual = 0;  ///< normalised as OpenFOAM does (scale-free)
};

/// Solves `m` for x (owned and ghost entries in, owned and ghost entries out)
/// and returns the linear iterations. `final` marks the last solve of a time
/// step, which a solver may take to a tighter tolerance (OpenFOAM's pFinal).
using ScalarSolver = std::function<int(const FaceMatrix& m, std::vector<Real>& x, bool final)>;

/// Residuals and work of one outer iteration.
struct OuterIterationReport {
  Real velocity_residual[3] = {0, 0, 0};
  Real pressure_residual = 0;
  Real continuity_error = 0;    ///< Σ_cells |Σ_f φ_f| over Σ_faces |φ_f| (scale-free)
  int velocity_iterations = 0;  ///< linear iterations of the whole step
  int pressure_iterations = 0;  ///< linear iterations of the whole step
  /// Overset: the largest net flux through one grid's fringe over the flux
  /// through it (fv/FringeBalance.hpp); 0 for a single grid.
  Real fringe_imbalance = 0;
  /// Normalised residuals of the turbulence equations (k, ω), when a model
  /// is attached (set_turbulence).
  std::array<Real, 2> turbulence_residual = {0, 0};
};

/// A turbulence model's solve within an outer iteration, after the pressure
/// correction: given the face fluxes relative to the faces' motion, the step
/// and whether it is the iteration's last, it solves its equations, hands the
/// solver its eddy viscosity (set_eddy_viscosity) and returns its residuals.
using TurbulenceStep =
    std::function<std::array<Real, 2>(const std::vector<Real>& relative_flux, Real dt,
                                      TimeScheme scheme, bool transient, bool last_outer)>;

/// The pressure–velocity solver of one grid.
class PimpleSolver {
 public:
  /// `boundaries` holds one condition per patch of the mesh. The solvers are
  /// called for the momentum components and for the pressure.
  PimpleSolver(const Communicator& comm, const LocalMesh& mesh, const PimpleOptions& options,
               const FluidProperties& fluid, std::vector<std::unique_ptr<FlowBoundary>> boundaries,
               ScalarSolver momentum_solver, ScalarSolver pressure_solver);

  /// Sets a uniform initial state (velocity, kinematic pressure) and fluxes.
  void initialise(const Vec3& velocity, Real pressure);
  /// Sets the initial state from functions of position (manufactured solutions,
  /// Taylor–Green).
  void initialise(const std::function<Vec3(const Vec3&)>& velocity,
                  const std::function<Real(const Vec3&)>& pressure);
  /// Overset coupling of this rank's cells: receptor rows and holes in every
  /// system from the next step on. The matrices given to the solvers carry
  /// its extra couplings, so their PETSc pattern must include
  /// overset_pattern(rows). The pressure reference, if the case needs one,
  /// moves to a field cell.
  void set_overset(OversetRows rows);
  /// New overset coupling after the grids have moved (re-assembly), from the
  /// next step on: like set_overset(), but the earlier time levels stay.
  /// Cells that were holes and now are not have no history of their own:
  /// at every time level they take their donors' values, receptors from
  /// their rows, newly uncovered field cells from `uncovered` (the same
  /// stencil form: its receptors are those cells, its donors any non-hole
  /// cells at hand), and the fluxes through their faces become the face
  /// velocity's, so the Rhie–Chow time correction starts from zero there.
  /// The matrices given to the solvers must carry overset_pattern(rows).
  /// Returns the number of owned cells so revived (this rank).
  Index reconnect(OversetRows rows, const OversetRows& uncovered);
  const OversetRows& overset() const { return m_overset; }
  /// Each grid's fringe mass balance after the last outer iteration (empty
  /// for a single grid).
  const std::vector<ZoneMassBalance>& fringe_balance() const { return m_fringe_balance; }

  /// Moves this rank's cells of component grid `zone` (every cell when
  /// `zone` is −1, e.g. a single grid moving with its body) rigidly by `step`
  /// before the next step(); `swept_volume` holds each local face's volume
  /// swept by this motion (mesh/SweptVolume, along its area vector, zero
  /// for faces of cells that stay). The next step convects with the flux
  /// relative to the faces' motion, φ − φ_mesh, φ_mesh from the swept
  /// volumes (BDF2: (3/2 δV^{n+1/2} − 1/2 δV^{n−1/2})/Δt), which closes on
  /// every cell to round-off (the geometric conservation law; volumes do
  /// not change). Fluxes of earlier time levels are carried to the turned
  /// faces so that the Rhie–Chow time correction still compares each with
  /// the face it went through. Transient only; InputError in steady mode.
  void move_rigidly(const RigidTransform& step, const std::vector<Real>& swept_volume,
                    std::int32_t zone = -1);

  /// Velocity of the frame the flow is solved in [m/s], for the steps from
  /// now on: far fields then see u∞ − v_frame (FlowState::frame_velocity).
  /// The frame's apparent force is the caller's body force.
  void set_frame_velocity(const Vec3& v) { m_state.frame_velocity = v; }

  /// Eddy viscosity on every face [m²/s], added to ν in the momentum
  /// diffusion from the next outer iteration on (empty: laminar).
  void set_eddy_viscosity(const std::vector<Real>& face_nu_t);
  /// The face eddy viscosity in use (empty: laminar) [m²/s].
  const std::vector<Real>& face_eddy_viscosity() const { return m_face_eddy_viscosity; }
  /// This rank's fixed-velocity boundary faces, and those of them whose
  /// viscous flux is second order (add_second_order_wall_flux: laminar runs,
  /// orthogonal wall cells): {second order, all}.
  std::array<Index, 2> second_order_wall_faces() const;
  /// Attaches a turbulence model, called at the end of every outer iteration.
  void set_turbulence(TurbulenceStep step) { m_turbulence = std::move(step); }

  /// A body-force source per unit mass, evaluated at cell centroids [m/s²].
  void set_body_force(std::function<Vec3(const Vec3&)> force) { m_body_force = std::move(force); }

  /// Advances one time step of size dt (transient) and returns the last outer
  /// iteration's report; steady mode ignores dt and does one SIMPLE iteration.
  /// Transient: begin_step, iterate until outer_tolerance or
  /// outer_iterations, end_step.
  OuterIterationReport step(Real dt);
  /// The same step in parts, for a driver that corrects free bodies between
  /// outer iterations (grids may move and reconnect while the step is
  /// pending: the mesh-motion fluxes follow). Transient only.
  void begin_step(Real dt);
  /// One outer iteration of the pending step (its iteration counts alone);
  /// `last_outer` takes the linear solves to their final tolerance.
  OuterIterationReport iterate(bool last_outer);
  /// Commits the pending step.
  void end_step();

  /// Writes everything the next step depends on (fields with boundary
  /// values, fluxes, the two previous time levels, step count, time; once
  /// grids have moved, also where the cells are, the last swept volumes and
  /// the overset rows in force), so that read_checkpoint() on the same grid
  /// and partition continues bit for bit. The caller gives the solvers
  /// matrices with the restored rows' pattern.
  void write_checkpoint(BinaryWriter& out) const;
  /// Restores what write_checkpoint() wrote; throws InputError on a mismatch.
  void read_checkpoint(BinaryReader& in);

  const FlowState& state() const { return m_state; }
  const FvGeometry& geometry() const { return m_geometry; }
  /// Velocity of owned and ghost cells.
  Vec3 velocity(Index cell) const;

  /// Pressure and viscous force on patch p, ρ·∫(−p n + ν ∂u/∂n) dA in the
  /// mesh's axes, summed over ranks [N]. Overset: faces of field cells only,
  /// so a surface that two grids share is counted once.
  void patch_force(Index p, Vec3& pressure_force, Vec3& viscous_force) const;
  /// Total force [N] on patch p and its moment [N m] about `about` (field
  /// cells' faces only, as patch_force), in the mesh's axes; summed over ranks.
  void patch_load(Index p, const Vec3& about, Vec3& force, Vec3& moment) const;

 private:
  const Communicator& m_comm;
  const LocalMesh& m_mesh;
  FvGeometry m_geometry;
  PimpleOptions m_options;
  FluidProperties m_fluid;
  std::vector<std::unique_ptr<FlowBoundary>> m_boundaries;
  ScalarSolver m_momentum_solver, m_pressure_solver;
  LeastSquaresWeights m_ls;           // velocity: every boundary face
  LeastSquaresWeights m_pressure_ls;  // pressure: not where p is a zero-gradient closure
  FlowState m_state;
  std::array<std::vector<Real>, 3> m_old, m_old_old;  // velocity at previous steps
  std::vector<Real> m_old_flux, m_old_old_flux;
  // Moving grids: volumes swept in the coming and in the last step (the
  // mesh-motion flux of the step being solved is in m_state).
  std::vector<Real> m_swept, m_swept_old;
  bool m_moved = false;  // some cell has moved since the start
  int m_steps_taken = 0;
  bool m_step_pending = false;
  Real m_dt = 0;    // of the pending (or last) step
  Real m_time = 0;  // time of the last completed step
  bool m_needs_reference = true;
  Index m_reference_cell = -1;  // owned cell holding global id 0 of this grid, or −1
  std::function<Vec3(const Vec3&)> m_body_force;
  TurbulenceStep m_turbulence;
  std::vector<Real> m_face_eddy_viscosity;  // empty: laminar
  OversetRows m_overset;
  std::vector<ZoneMassBalance> m_fringe_balance;

  void update_boundaries();
  /// Whether walls take the second-order derivative: laminar runs only
  /// (no turbulence model and no eddy viscosity given).
  bool second_order_walls() const {
    return m_options.second_order_wall_gradient && !m_turbulence && m_face_eddy_viscosity.empty();
  }
  /// Mesh-motion fluxes of the pending step from the swept volumes.
  void update_mesh_flux();
  void integrate_patch(Index p, const Vec3& about, Vec3& pressure_force, Vec3& viscous_force,
                       Vec3& moment) const;
  /// The lowest global id among field cells holds the pressure level.
  void choose_reference_cell();
  void impose_overset(const std::vector<Real>& x, FaceMatrix& m) const;
  /// Throws NumericalError on every rank when a value is not finite or a
  /// speed exceeds the limit, naming the field, the cell and where it is.
  void check_divergence() const;
  void exchange(std::vector<Real>& cell_values) const;
  void exchange(std::vector<Vec3>& cell_vectors) const;
  std::vector<Vec3> pressure_gradient();
  OuterIterationReport outer_iteration(Real dt, bool transient, bool last_outer);
  void correct_velocity(const std::array<std::vector<Real>, 3>& h_by_a,
                        const std::vector<Real>& r_a, const std::vector<Vec3>& grad_p);
};

}  // namespace oversea
