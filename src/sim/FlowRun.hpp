#pragma once
// `oversea run` with a flow: the time loop over one grid (overset coupling of
// several grids arrives with the assembly issue), with monitors, history.csv,
// VTK fields and the case's figures of merit.

#include <filesystem>
#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FlowCase.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// Solves the flow of `flow` on `grids` and returns the summary's flow part.
/// Throws NumericalError (after writing the last good fields to vtk/) when the
/// solution blows up, InputError for a case it cannot run. Collective.
Json run_flow(const std::vector<ComponentGrid>& grids, const FlowCase& flow,
              const std::filesystem::path& case_directory, const OutputDirectory& out,
              bool write_vtk, int vtk_interval, const Communicator& comm, Log& log);

}  // namespace oversea
