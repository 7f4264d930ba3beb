#include "bodies/DofMask.hpp"

#include <algorithm>

#include "core/Error.hpp"

namespace oversea {

const std::array<std::string, 6>& dof_names() {
  static const std::array<std::string, 6> names = {"surge", "sway",  "heave",
                                                   "roll",  "pitch", "yaw"};
  return names;
}

DofMask DofMask::from_names(const std::initializer_list<std::string>& free_dofs) {
  std::array<bool, 6> free{};
  const auto& names = dof_names();
  for (const std::string& n : free_dofs) {
    const auto it = std::find(names.begin(), names.end(), n);
    require_input(it != names.end(), "unknown degree of freedom '" + n +
                                         "'; valid: surge, sway, heave, roll, pitch, yaw");
    free[static_cast<std::size_t>(it - names.begin())] = true;
  }
  return DofMask(free);
}

int DofMask::n_free() const {
  return static_cast<int>(std::count(m_free.begin(), m_free.end(), true));
}

Vec6 DofMask::apply(const Vec6& v) const {
  Vec6 out = v;
  for (int i = 0; i < 6; ++i)
    if (!is_free(i))
      out(i) = 0;
  return out;
}

}  // namespace oversea
