#pragma once
// What the flow solver does with a cell after overset assembly.

#include <cstdint>
#include <string_view>

namespace oversea {

/// Status of a cell. The values are the iblank written to VTK: 1 solved,
/// 0 not used, −1 interpolated, −2 should be interpolated but found no donor.
enum class CellStatus : std::int8_t {
  field = 1,      ///< solved by the flow equations on its own grid
  hole = 0,       ///< inside a body, or deep in a finer grid's region: not used
  receptor = -1,  ///< value interpolated from donor cells of another grid
  orphan = -2     ///< a receptor without a valid donor (extrapolated or failed)
};

/// The iblank integer of a status (for VTK output).
inline int iblank(CellStatus status) {
  return static_cast<int>(status);
}

/// Lower-case name of a status, for messages.
inline std::string_view to_string(CellStatus status) {
  switch (status) {
    case CellStatus::field:
      return "field";
    case CellStatus::hole:
      return "hole";
    case CellStatus::receptor:
      return "receptor";
    case CellStatus::orphan:
      return "orphan";
  }
  return "unknown";
}

}  // namespace oversea
