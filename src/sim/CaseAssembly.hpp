#pragma once
// Overset assembly of a case's component grids: the assembly section's
// options, the descriptors handed to assembly/, and the per-grid statistics
// for the log and summary.json.

#include <filesystem>
#include <memory>
#include <vector>

#include "assembly/AssemblyOptions.hpp"
#include "assembly/OversetConnectivity.hpp"
#include "assembly/OversetGrid.hpp"
#include "core/CaseSection.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/ComponentGrid.hpp"

namespace oversea {

/// Whether the grids need assembly: more than one grid.
bool needs_assembly(const std::vector<ComponentGrid>& grids);

/// The optional `assembly:` section (fringe_layers, max_orphans,
/// implicit_hole_cutting), finished.
AssemblyOptions read_assembly_options(const CaseSection& root);

/// The grids and their connectivity. The descriptors point into `grids`,
/// which must outlive this.
struct CaseAssembly {
  std::vector<OversetGrid> descriptors;
  OversetConnectivity connectivity;
};

/// Assembles the grids as placed and logs each grid's counts. With
/// `orphan_file`, any orphans are written there (a .vtp of their centres,
/// with their grid and cell) before the limit is checked, so a run stopped
/// by them shows where they are. Throws InputError (orphans above the
/// limit, names the grid and where).
std::unique_ptr<CaseAssembly> assemble_case(const std::vector<ComponentGrid>& grids,
                                            const AssemblyOptions& options, Log& log,
                                            const std::filesystem::path& orphan_file = {});

/// Per-grid statistics for summary.json.
Json assembly_json(const CaseAssembly& assembly);

}  // namespace oversea
