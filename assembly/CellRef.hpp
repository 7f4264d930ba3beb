#pragma once
// Names one cell of one component grid by (grid index, global cell id), the
// address that survives when receptors and donors are later spread over ranks.

#include <compare>

#include "core/Types.hpp"

namespace oversea {

/// A cell of the assembled system: grid index in the OversetGrid list and
/// the cell's global id inside that grid.
struct CellRef {
  int grid = -1;
  GlobalIndex cell = -1;

  /// True when this names a cell (grid ≥ 0).
  bool valid() const { return grid >= 0 && cell >= 0; }
  friend auto operator<=>(const CellRef&, const CellRef&) = default;
};

}  // namespace oversea
