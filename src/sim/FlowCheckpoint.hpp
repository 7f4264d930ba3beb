#pragma once
// Checkpoints of a flow run: the solver's state on every rank plus what the
// time loop has accumulated (step, time, history rows, force samples), so that
// `oversea run CASE --restart DIR` continues bit for bit where DIR stopped.
//
// Layout of DIR/checkpoint/: flow_rank<r>.bin per rank, then checkpoint.json
// (written last, so a run killed while writing leaves the previous checkpoint
// or none, never half of one). A restart needs the same grid and the same
// number of ranks (the partition is then the same).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// What a run records of one free body over its steps.
struct BodyRunRecord {
  int correctors = 0;          ///< over the run
  int unconverged_steps = 0;   ///< max_correctors reached without converging
  int diverging_steps = 0;     ///< ... with the corrections growing
  Real last_increment = 0;     ///< velocity increment of the last corrector [m/s]
  Real max_sinking_speed = 0;  ///< largest inertial velocity along gravity (+z) [m/s]
};

/// What the time loop has accumulated up to a step.
struct FlowRunProgress {
  int step = 0;         ///< steps completed
  Real time = 0;        ///< [s] (steady: iterations)
  int outer_total = 0;  ///< outer iterations so far
  long long pressure_iterations = 0;
  std::string history_rows;                             ///< history.csv without its header line
  std::vector<Real> sample_time, sample_cd, sample_cl;  ///< cylinder cases
  std::vector<Real> sample_delta_p;                     ///< cylinder cases with pressure probes
  Real max_continuity = 0;                              ///< largest continuity error so far
  Real max_fringe = 0;                                  ///< largest fringe imbalance so far
  std::int64_t max_orphans = 0, max_revived = 0;        ///< moving overset: worst re-assembly
  std::vector<Real> min_clearance, min_clearance_time;  ///< per body pair [m], [s]
  std::vector<BodyRunRecord> body_records;              ///< per free body
  /// Bodies' integrators and moving grids' search hints, as the run wrote
  /// them (RigidBody, MovingOverset::write_checkpoint).
  std::string motion_state;
  /// The turbulence model's fields (SstModel::write_checkpoint); empty when
  /// laminar.
  std::string turbulence_state;
  /// On several ranks, the time up to which the moving grids' ghosts were
  /// found from their prescribed motions (its time.steps); −1 for none.
  Real moving_ghosts_until = -1;
};

/// Writes `dir` (created if needed) atomically file by file. Collective.
void write_flow_checkpoint(const std::filesystem::path& dir, const PimpleSolver& solver,
                           const FlowRunProgress& progress, const Communicator& comm);

/// Restores `solver` from the checkpoint in `run_dir`/checkpoint and returns
/// the progress. Throws InputError naming the file when there is none, when
/// it was written on another number of ranks, when its moving grids' ghosts
/// were found up to another time than `moving_ghosts_until` (this run's), or
/// when it does not fit the grid. Collective.
FlowRunProgress read_flow_checkpoint(const std::filesystem::path& run_dir, PimpleSolver& solver,
                                     const Communicator& comm, Real moving_ghosts_until = -1);

}  // namespace oversea
