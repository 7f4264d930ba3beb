#include "grids/NacaSection.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/Error.hpp"

namespace oversea {
namespace {

Real last_coefficient(bool closed) {
  return closed ? 0.1036 : 0.1015;
}

void require_thickness(Real t) {
  require_input(std::isfinite(t) && t > 0 && t < 1,
                "NACA section: thickness ratio must be in (0, 1), got " + std::to_string(t));
}

}  // namespace

Real naca_half_thickness(Real x, Real t, bool closed) {
  require_thickness(t);
  if (!(x >= 0 && x <= 1))
    throw InputError("NACA section: x/c must be in [0, 1], got " + std::to_string(x));
  return 5 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          last_coefficient(closed) * x * x * x * x);
}

Real naca_half_thickness_slope(Real x, Real t, bool closed) {
  require_thickness(t);
  if (!(x > 0 && x <= 1))
    throw InputError("NACA section: the slope needs x/c in (0, 1], got " + std::to_string(x));
  return 5 * t *
         (0.5 * 0.2969 / std::sqrt(x) - 0.1260 - 2 * 0.3516 * x + 3 * 0.2843 * x * x -
          4 * last_coefficient(closed) * x * x * x);
}

Real naca_section_area(Real t, bool closed) {
  require_thickness(t);
  // ∫₀¹ x^½ = 2/3, x = 1/2, x² = 1/3, x³ = 1/4, x⁴ = 1/5.
  return 10 * t *
         (0.2969 * 2 / 3 - 0.1260 / 2 - 0.3516 / 3 + 0.2843 / 4 - last_coefficient(closed) / 5);
}

std::vector<Vec3> naca_outline(Real t, int n, bool closed) {
  require_thickness(t);
  require_input(n >= 2, "NACA section: at least 2 intervals per side, got " + std::to_string(n));
  std::vector<Vec3> points;
  for (int i = 0; i <= n; ++i) {
    const Real x = 0.5 * (1 - std::cos(std::numbers::pi * i / n));
    points.emplace_back(x, naca_half_thickness(x, t, closed), 0.0);
  }
  // Back along the lower side; a closed edge is one point, an open one two.
  for (int i = closed ? n - 1 : n; i >= 1; --i) {
    const Real x = 0.5 * (1 - std::cos(std::numbers::pi * i / n));
    points.emplace_back(x, -naca_half_thickness(x, t, closed), 0.0);
  }
  return points;
}

}  // namespace oversea
