#pragma once
// Overset assembly of component grids: hole cutting by bodies, implicit hole
// cutting by cell size, fringes, donor search and interpolation weights.
// Pure geometry on whole grids (cell ids are global ids); the parallel version
// will spread receptors and donors over ranks with the same CellRef addresses.

#include <vector>

#include <string>
#include "assembly/AssemblyOptions.hpp"

#include "assembly/OversetConnectivity.hpp"
#include "assembly/OversetGrid.hpp"

namespace oversea {

/// Assembles the grids as placed by their current transforms.
///
/// Statuses: a cell whose centre lies inside any body is a hole. A cell is
/// covered when another grid's cell containing its centre wins (higher
/// priority, or equal priority and smaller volume by options'
/// volume_ratio_margin when implicit hole cutting is on). Covered cells within
/// fringe_layers face layers of their grid's field cells are receptors, deeper
/// ones holes; cells next to overset patches, and uncovered cells within
/// fringe_layers of a body hole, are receptors always. A receptor whose donor
/// is not a field cell makes that donor field if it was only covered, or
/// becomes field itself if the donor must stay a receptor; this repeats until
/// every receptor's donor is a field cell, unless none exists: then the field
/// cells around the receptor or hole cell containing its centre (walking
/// through receptors and body-cut cells, at most fringe_layers + 2 face layers
/// out) are its donors, reported in indirect_donor_cases — except beside a
/// hole cut by a body that no grid fits with walls. Donors are always field
/// cells, so receptor rows never chain. A receptor with neither is an orphan.
///
/// `hints`, the previous update's connectivity of the same grids, seeds the
/// donor search (ignored if its sizes do not match). Throws InputError naming
/// grid, count and first locations if orphans exceed options.max_orphans, and
/// naming the grid for bad descriptors (missing mesh, unknown patch, partial grid).
OversetConnectivity assemble(const std::vector<OversetGrid>& grids,
                             const AssemblyOptions& options = {},
                             const OversetConnectivity* hints = nullptr);

/// Throws InputError naming the grids, their orphan counts and first
/// locations if `connectivity` has more than `max_orphans` orphans (what
/// assemble() does with options.max_orphans); `where_written`, if not empty,
/// is added to the message as the file that locates them all.
void check_orphan_limit(const OversetConnectivity& connectivity, int max_orphans,
                        const std::string& where_written = {});

}  // namespace oversea
