#pragma once
// Fills ghost-cell values from their owning ranks according to a HaloPlan.

#include <span>

#include "core/Communicator.hpp"
#include "mesh/Partition.hpp"

namespace oversea {

/// Updates the ghost entries of a cell field with `components` values per cell
/// (cell c's values at [c·components, (c+1)·components)). Collective over the
/// ranks named in the plan.
void exchange_halo(const Communicator& comm, const HaloPlan& plan, std::span<Real> field,
                   int components = 1);

}  // namespace oversea
