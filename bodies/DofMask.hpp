#pragma once
// Which of the six body-axis degrees of freedom [u v w p q r] are free.

#include <array>
#include <string>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Free/fixed flags for surge, sway, heave, roll, pitch, yaw (body axes). A
/// fixed DOF keeps its body-axis velocity (prescribed or initial): its
/// acceleration is zero and its equation of motion is replaced by that
/// constraint, whose reaction load is not computed.
class DofMask {
 public:
  /// All six DOFs free.
  DofMask() { m_free.fill(true); }
  /// Flags in the order surge, sway, heave, roll, pitch, yaw.
  explicit DofMask(const std::array<bool, 6>& free) : m_free(free) {}
  /// All six free.
  static DofMask all_free() { return DofMask(); }
  /// Surge, heave and pitch free; sway, roll, yaw fixed (vertical-plane runs).
  static DofMask surge_heave_pitch() { return DofMask({true, false, true, false, true, false}); }
  /// From names, e.g. {"surge", "heave", "pitch"}; InputError lists the valid names.
  static DofMask from_names(const std::initializer_list<std::string>& free_dofs);

  /// Whether DOF `i` (0 = surge … 5 = yaw) is free.
  bool is_free(int i) const { return m_free[static_cast<std::size_t>(i)]; }
  /// Number of free DOFs.
  int n_free() const;
  /// `v` with the fixed components set to zero.
  Vec6 apply(const Vec6& v) const;

 private:
  std::array<bool, 6> m_free;
};

/// Names of the six DOFs: surge, sway, heave, roll, pitch, yaw.
const std::array<std::string, 6>& dof_names();

}  // namespace oversea
