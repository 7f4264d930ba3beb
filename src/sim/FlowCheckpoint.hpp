#pragma once
// Checkpoints of a flow run: the solver's state on every rank plus what the
// time loop has accumulated (step, time, history rows, force samples), so that
// `oversea run CASE --restart DIR` continues bit for bit where DIR stopped.
//
// Layout of DIR/checkpoint/: flow_rank<r>.bin per rank, then checkpoint.json
// (written last, so a run killed while writing leaves the previous checkpoint
// or none, never half of one). A restart needs the same grid and the same
// number of ranks (the partition is then the same).

#include <filesystem>
#include <string>
#include <vector>

#include "core/Communicator.hpp"
#include "flow/PimpleSolver.hpp"

namespace oversea {

/// What the time loop has accumulated up to a step.
struct FlowRunProgress {
  int step = 0;         ///< steps completed
  Real time = 0;        ///< [s] (steady: iterations)
  int outer_total = 0;  ///< outer iterations so far
  long long pressure_iterations = 0;
  std::string history_rows;                             ///< history.csv without its header line
  std::vector<Real> sample_time, sample_cd, sample_cl;  ///< cylinder cases
  std::vector<Real> sample_delta_p;                     ///< cylinder cases with pressure probes
};

/// Writes `dir` (created if needed) atomically file by file. Collective.
void write_flow_checkpoint(const std::filesystem::path& dir, const PimpleSolver& solver,
                           const FlowRunProgress& progress, const Communicator& comm);

/// Restores `solver` from the checkpoint in `run_dir`/checkpoint and returns
/// the progress. Throws InputError naming the file when there is none, when
/// it was written on another number of ranks, or when it does not fit the
/// grid. Collective.
FlowRunProgress read_flow_checkpoint(const std::filesystem::path& run_dir, PimpleSolver& solver,
                                     const Communicator& comm);

}  // namespace oversea
