#pragma once
// `oversea run` with a flow: the time loop over one grid or over the
// composite mesh of an overset case (its grids fixed or moving), with
// monitors, history.csv, VTK fields and the case's figures of merit.

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/CaseAssembly.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// How `oversea run` drives the time loop beyond the case's flow sections.
struct FlowRunOptions {
  std::filesystem::path case_directory;  ///< relative data files are found here
  bool write_vtk = true;
  int vtk_interval = 0;         ///< fields every N steps (0: at the end only)
  int checkpoint_interval = 0;  ///< checkpoint every N steps (0: at the end only)
  /// Output directory of an earlier run of the case to continue from.
  std::optional<std::filesystem::path> restart_from;
  /// Stop (with a checkpoint) after this many steps of this invocation, as a
  /// batch job's time limit would; 0: run to time.steps.
  int stop_after = 0;
  /// Overset connectivity of the grids (several grids or overset patches);
  /// the grids are then solved as one composite mesh.
  const CaseAssembly* assembly = nullptr;
  /// The case's assembly options: moving grids are assembled again each step.
  AssemblyOptions assembly_options;
  /// When set, receives (time, total wall force [N] of `force_patch`) after
  /// every step: what a comparison of two runs needs (frame-comparison).
  std::vector<std::pair<Real, Vec3>>* force_history = nullptr;
  std::string force_patch;
};

/// Solves the flow of `flow` on `grids` and returns the summary's flow part.
/// Takes the grids because it frees each whole-grid mesh once the rank's part
/// is extracted (DESIGN.md: every rank keeps only its part).
/// Throws NumericalError (after writing the last good fields to vtk/) when the
/// solution blows up, InputError for a case it cannot run. Collective.
Json run_flow(std::vector<ComponentGrid> grids, const FlowCase& flow, const FlowRunOptions& options,
              const OutputDirectory& out, const Communicator& comm, Log& log);

}  // namespace oversea
