#pragma once
// The meshing stage shared by `oversea mesh`, `run` and `demo`: check every
// component grid, distribute it over the ranks, write it for ParaView and
// summarise its quality.

#include <vector>

#include "core/Communicator.hpp"
#include "core/Json.hpp"
#include "core/Log.hpp"
#include "sim/CaseAssembly.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/OutputDirectory.hpp"

namespace oversea {

/// Checks each grid (InputError naming grid and cell for a broken one), logs
/// its statistics, writes per-rank .vtu pieces (with a .pvtu index on several
/// ranks), body surfaces as .vtp, and the vtk/grids.pvd and vtk/bodies.pvd
/// collections. With an overset `assembly`, each grid's cells carry its
/// iblank (1 field, 0 hole, −1 receptor, −2 orphan) as the `iblank` field, so
/// ParaView can hide holes (Threshold iblank ≠ 0). Returns the per-grid JSON
/// for summary.json. Collective.
Json mesh_grids(const std::vector<ComponentGrid>& grids, const OutputDirectory& out, bool write_vtk,
                const Communicator& comm, Log& log, const CaseAssembly* assembly = nullptr);

}  // namespace oversea
