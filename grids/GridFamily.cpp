#include "grids/GridFamily.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace oversea {

std::string to_string(GridLevel level) {
  switch (level) {
    case GridLevel::coarse:
      return "coarse";
    case GridLevel::medium:
      return "medium";
    case GridLevel::fine:
      return "fine";
  }
  return "?";
}

Real GridFamily::ratio() const {
  switch (m_level) {
    case GridLevel::coarse:
      return 1 / std::sqrt(2.0);
    case GridLevel::fine:
      return std::sqrt(2.0);
    case GridLevel::medium:
      break;
  }
  return 1.0;
}

Index GridFamily::count(Index n) const {
  if (n <= 1)
    return n;
  return std::max<Index>(1, static_cast<Index>(std::lround(static_cast<Real>(n) * ratio())));
}

Index GridFamily::even_count(Index n) const {
  return std::max<Index>(2,
                         2 * static_cast<Index>(std::lround(0.5 * static_cast<Real>(n) * ratio())));
}

Real GridFamily::spacing(Real h) const {
  return h / ratio();
}

Real GridFamily::growth(Real r) const {
  return std::pow(r, 1 / ratio());
}

std::string GridFamily::describe() const {
  std::ostringstream d;
  d.precision(6);
  d << "grid family: " << to_string(m_level) << " (ratio " << ratio()
    << " against the grids as written)";
  return d.str();
}

}  // namespace oversea
