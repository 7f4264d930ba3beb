#include "grids/SectionThickness.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "grids/NacaSection.hpp"

namespace oversea {
namespace {

// SUBOFF's sail in the report's feet, x from the hull's nose.
constexpr Real k_sail_le = 3.032986, k_sail_te = 4.241319, k_sail_zmax = 0.109375;
constexpr Real k_sail_fore_end = 3.358507, k_sail_aft_start = 3.559028;
constexpr Real k_sail_chord = k_sail_te - k_sail_le;

// The forebody's bracket and its derivative in D = 3.072 (x − x_LE):
// 2.094759 A + 0.2071781 B + C, A = 2D(D−1)⁴, B = D²(D−1)³/3, C = 1 − (D−1)⁴(4D+1).
Real sail_fore(Real d) {
  const Real e = d - 1;
  return 2.094759 * 2 * d * std::pow(e, 4) + 0.2071781 * d * d * std::pow(e, 3) / 3 + 1 -
         std::pow(e, 4) * (4 * d + 1);
}
Real sail_fore_slope(Real d) {
  const Real e = d - 1;
  return 2.094759 * 2 * (std::pow(e, 4) + 4 * d * std::pow(e, 3)) +
         0.2071781 / 3 * (2 * d * std::pow(e, 3) + 3 * d * d * e * e) -
         (4 * std::pow(e, 3) * (4 * d + 1) + 4 * std::pow(e, 4));
}
// The afterbody's bracket in E = (x_TE − x)/0.6822917:
// 2.238361 E(E−1)⁴ + 3.106529 E²(E−1)³ + 1 − (E−1)⁴(4E+1).
Real sail_aft(Real e) {
  const Real f = e - 1;
  return 2.238361 * e * std::pow(f, 4) + 3.106529 * e * e * std::pow(f, 3) + 1 -
         std::pow(f, 4) * (4 * e + 1);
}
Real sail_aft_slope(Real e) {
  const Real f = e - 1;
  return 2.238361 * (std::pow(f, 4) + 4 * e * std::pow(f, 3)) +
         3.106529 * (2 * e * std::pow(f, 3) + 3 * e * e * f * f) -
         (4 * std::pow(f, 3) * (4 * e + 1) + 4 * std::pow(f, 4));
}

}  // namespace

SectionThickness SectionThickness::naca(Real t) {
  naca_half_thickness(0.5, t, true);  // validates t
  return {Kind::naca, t};
}
SectionThickness SectionThickness::suboff_sail() {
  return {Kind::suboff_sail, 2 * k_sail_zmax / k_sail_chord};
}
SectionThickness SectionThickness::suboff_fin() {
  return {Kind::suboff_fin, 0.0};
}

Real SectionThickness::half_thickness(Real x) const {
  if (!(x >= 0 && x <= 1))
    throw InputError("section: x/c must be in [0, 1], got " + std::to_string(x));
  switch (m_kind) {
    case Kind::naca:
      return naca_half_thickness(x, m_t, true);
    case Kind::suboff_fin:
      return std::max(0.0, 0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                               0.2852 * x * x * x - 0.1045 * x * x * x * x);
    case Kind::suboff_sail: {
      const Real feet = k_sail_le + x * k_sail_chord;
      Real z = k_sail_zmax;
      if (feet < k_sail_fore_end)
        z = k_sail_zmax * std::sqrt(std::max(0.0, sail_fore(3.072 * (feet - k_sail_le))));
      else if (feet > k_sail_aft_start)
        z = k_sail_zmax * sail_aft((k_sail_te - feet) / 0.6822917);
      return std::max(0.0, z / k_sail_chord);
    }
  }
  return 0;
}

Real SectionThickness::slope(Real x) const {
  if (!(x > 0 && x <= 1))
    throw InputError("section: the slope needs x/c in (0, 1], got " + std::to_string(x));
  switch (m_kind) {
    case Kind::naca:
      return naca_half_thickness_slope(x, m_t, true);
    case Kind::suboff_fin:
      return 0.5 * 0.2969 / std::sqrt(x) - 0.1260 - 2 * 0.3516 * x + 3 * 0.2852 * x * x -
             4 * 0.1045 * x * x * x;
    case Kind::suboff_sail: {
      const Real feet = k_sail_le + x * k_sail_chord;
      if (feet < k_sail_fore_end) {
        const Real d = 3.072 * (feet - k_sail_le);
        const Real bracket = std::max(sail_fore(d), 1e-300);
        return k_sail_zmax * 0.5 / std::sqrt(bracket) * sail_fore_slope(d) * 3.072;
      }
      if (feet > k_sail_aft_start) {
        const Real e = (k_sail_te - feet) / 0.6822917;
        return -k_sail_zmax * sail_aft_slope(e) / 0.6822917;
      }
      return 0.0;
    }
  }
  return 0;
}

Real SectionThickness::thickness_ratio() const {
  if (m_kind != Kind::suboff_fin)
    return m_t;
  Real y = 0;
  for (int q = 0; q <= 2000; ++q)
    y = std::max(y, half_thickness(q / 2000.0));
  return 2 * y;
}

std::string SectionThickness::describe() const {
  std::ostringstream d;
  switch (m_kind) {
    case Kind::naca:
      d << "NACA 00" << static_cast<int>(std::lround(100 * m_t));
      break;
    case Kind::suboff_sail:
      d << "SUBOFF sail (Groves, Huang & Chang 1989)";
      break;
    case Kind::suboff_fin:
      d << "SUBOFF stern appendage (Groves, Huang & Chang 1989)";
      break;
  }
  return d.str();
}

}  // namespace oversea
