#include "grids/ShipHullForm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "grids/GaussLegendre.hpp"

namespace oversea {
namespace {

// ∫₀¹ f(u) du for integrands like (1 − u)^α (α > 0) at u = 1: the substitution
// u = 1 − (1 − t)⁴ makes them smooth in t, then 8-point Gauss–Legendre on 64
// panels (exact to round-off for the exponents the form allows).
template <class F>
Real integrate_to_pole(F&& f) {
  constexpr int panels = 64;
  Real sum = 0;
  for (int k = 0; k < panels; ++k) {
    sum += gauss_legendre_8(
        [&](Real t) {
          const Real s = 1 - t;
          return f(1 - s * s * s * s) * 4 * s * s * s;
        },
        static_cast<Real>(k) / panels, static_cast<Real>(k + 1) / panels);
  }
  return sum;
}

// cos θ and sin θ, exactly 0 at the waterline and the keel: the section's
// powers |cos θ|^(2/n) would turn cos(π/2) ≈ 6e-17 into 1e-4.
std::pair<Real, Real> section_direction(Real theta) {
  Real c = std::cos(theta), s = std::sin(theta);
  if (std::abs(c) < 1e-14)
    c = 0;
  if (std::abs(s) < 1e-14)
    s = 0;
  return {c, s};
}

// Superellipse quadrant (1 − u^p)^(1/p) and its derivative in u.
Real quadrant(Real u, Real p) {
  return u >= 1 ? 0.0 : std::pow(1 - std::pow(u, p), 1 / p);
}
Real quadrant_slope(Real u, Real p) {
  return -std::pow(u, p - 1) * std::pow(1 - std::pow(u, p), 1 / p - 1);
}

// ∫₀¹ (1 − t^n)^(1/n) t dt: the first moment of a half superellipse's depth.
Real depth_moment(Real n) {
  return integrate_to_pole([n](Real t) { return quadrant(t, n) * t; });
}

Real local_exponent(Real midship, Real fullness) {
  return 2 + (midship - 2) * fullness;
}

void validate(const ShipHullFormOptions& o) {
  std::ostringstream m;
  auto finite_positive = [](Real v) { return std::isfinite(v) && v > 0; };
  if (!finite_positive(o.length)) {
    m << "length (" << o.length << " m) must be positive";
  } else if (!(std::isfinite(o.beam) && o.beam >= 0)) {
    m << "beam (" << o.beam << " m) must be positive, or 0 to solve it from the displacement";
  } else if (!finite_positive(o.draught)) {
    m << "draught (" << o.draught << " m) must be positive";
  } else if (o.beam == 0 && !(finite_positive(o.displacement) && finite_positive(o.density))) {
    m << "displacement (" << o.displacement << " t) and density (" << o.density
      << " kg/m^3) must be positive when beam is 0";
  } else if (!(o.block_coefficient > 0 && o.block_coefficient < 1)) {
    m << "block_coefficient (" << o.block_coefficient << ") must lie in (0, 1)";
  } else if (!(o.section_exponent >= 2 && o.section_exponent <= 50)) {
    m << "section_exponent (" << o.section_exponent
      << ") must lie in [2, 50] (2 elliptic sections, larger fuller)";
  } else if (!(o.entrance_share > 0 && o.entrance_share < 1)) {
    m << "entrance_share (" << o.entrance_share << ") must lie in (0, 1)";
  } else {
    for (const auto& [name, value] : {std::pair{"bow_exponent", o.bow_exponent},
                                      std::pair{"stern_exponent", o.stern_exponent}}) {
      if (!(value >= 1.5 && value <= 6)) {
        m << name << " (" << value << ") must lie in [1.5, 6]";
        break;
      }
    }
    for (const auto& [name, value] : {std::pair{"forefoot_share", o.forefoot_share},
                                      std::pair{"stern_rise_share", o.stern_rise_share}}) {
      if (m.str().empty() && !(value > 0 && value <= 1))
        m << name << " (" << value << ") must lie in (0, 1]";
    }
    if (m.str().empty())
      return;
  }
  throw InputError(m.str());
}

}  // namespace

Real superellipse_section_coefficient(Real n) {
  const Real g = std::tgamma(1 + 1 / n);
  return g * g / std::tgamma(1 + 2 / n);
}

Real ship_end_fullness(Real p, Real lambda, Real midship_exponent) {
  const Real c_mid = superellipse_section_coefficient(midship_exponent);
  auto sectional = [&](Real g, Real h) {
    return g * h * superellipse_section_coefficient(local_exponent(midship_exponent, g * h)) /
           c_mid;
  };
  // Split where the depth starts to fall: full depth before, both falling after.
  const Real flat = 1 - lambda;
  const Real before =
      flat * integrate_to_pole([&](Real t) { return sectional(quadrant(flat * t, p), 1.0); });
  const Real after = lambda * integrate_to_pole([&](Real v) {
                       return sectional(quadrant(flat + lambda * v, p), quadrant(v, p));
                     });
  return before + after;
}

ShipHullForm::ShipHullForm(const ShipHullFormOptions& options) : m_o(options) {
  validate(m_o);
  const Real cm = section_coefficient();
  const Real fb = end_fullness(true);
  const Real fs = end_fullness(false);
  const Real f = m_o.entrance_share;
  const Real ends = f * fb + (1 - f) * fs;  // fullness of the non-parallel length
  const Real cb = m_o.block_coefficient;
  if (!(cb < cm)) {
    std::ostringstream m;
    m << "block_coefficient (" << cb << ") must be below the midship section coefficient " << cm
      << " of section_exponent " << m_o.section_exponent
      << " (the hull needs ends); raise section_exponent or lower block_coefficient";
    throw InputError(m.str());
  }
  // C_B / C_M = 1 − (λ/L)(1 − ends), λ the length of bow and stern together.
  const Real lambda = m_o.length * (1 - cb / cm) / (1 - ends);
  if (!(lambda <= m_o.length)) {
    std::ostringstream m;
    m << "block_coefficient (" << cb << ") is below the smallest these end shapes allow, "
      << cm * ends << " (no parallel midbody); lower bow_exponent or stern_exponent, or "
      << "section_exponent";
    throw InputError(m.str());
  }
  m_x_fore = f * lambda;
  m_x_aft = m_o.length - (1 - f) * lambda;
  m_beam = m_o.beam > 0 ? m_o.beam
                        : m_o.displacement * 1000 / m_o.density / (cb * m_o.length * m_o.draught);
}

Real ShipHullForm::end_fullness(bool bow) const {
  return bow ? ship_end_fullness(m_o.bow_exponent, m_o.forefoot_share, m_o.section_exponent)
             : ship_end_fullness(m_o.stern_exponent, m_o.stern_rise_share, m_o.section_exponent);
}

ShipHullForm::End ShipHullForm::end_at(Real x) const {
  if (x < m_x_fore) {
    const Real entrance = m_x_fore, foot = m_o.forefoot_share * entrance;
    return {(entrance - x) / entrance, x < foot ? (foot - x) / foot : 0.0, -1 / entrance, -1 / foot,
            m_o.bow_exponent};
  }
  if (x > m_x_aft) {
    const Real run = m_o.length - m_x_aft, rise = m_o.stern_rise_share * run;
    const Real rise_start = m_o.length - rise;
    return {(x - m_x_aft) / run, x > rise_start ? (x - rise_start) / rise : 0.0, 1 / run, 1 / rise,
            m_o.stern_exponent};
  }
  return {0.0, 0.0, 0.0, 0.0, 2.0};
}

Real ShipHullForm::half_breadth(Real x) const {
  if (x <= 0 || x >= m_o.length)
    return 0.0;
  const End e = end_at(x);
  return 0.5 * m_beam * quadrant(e.u_plan, e.p);
}

Real ShipHullForm::depth(Real x) const {
  if (x <= 0 || x >= m_o.length)
    return 0.0;
  const End e = end_at(x);
  return m_o.draught * quadrant(e.u_profile, e.p);
}

Real ShipHullForm::half_breadth_slope(Real x) const {
  const End e = end_at(x);
  return e.u_plan == 0 ? 0.0 : 0.5 * m_beam * quadrant_slope(e.u_plan, e.p) * e.rate_plan;
}

Real ShipHullForm::depth_slope(Real x) const {
  const End e = end_at(x);
  return e.u_profile == 0 ? 0.0 : m_o.draught * quadrant_slope(e.u_profile, e.p) * e.rate_profile;
}

Real ShipHullForm::largest_end_exponent() const {
  return std::max(m_o.bow_exponent, m_o.stern_exponent);
}

Real ShipHullForm::section_exponent(Real x) const {
  return local_exponent(m_o.section_exponent,
                        half_breadth(x) / (0.5 * m_beam) * depth(x) / m_o.draught);
}

Real ShipHullForm::section_exponent_slope(Real x) const {
  const Real g = half_breadth(x) / (0.5 * m_beam), h = depth(x) / m_o.draught;
  const Real g_slope = half_breadth_slope(x) / (0.5 * m_beam);
  const Real h_slope = depth_slope(x) / m_o.draught;
  return (m_o.section_exponent - 2) * (g_slope * h + g * h_slope);
}

Vec3 ShipHullForm::point(Real x, Real theta) const {
  const auto [c, s] = section_direction(theta);
  const Real e = 2 / section_exponent(x);
  return {x, half_breadth(x) * std::copysign(std::pow(std::abs(c), e), c),
          depth(x) * std::pow(std::abs(s), e)};
}

Vec3 ShipHullForm::normal(Real x, Real theta) const {
  if (x <= 0)
    return {-1, 0, 0};
  if (x >= m_o.length)
    return {1, 0, 0};
  // ∇(|y/b|^n + (z/d)^n) with n = n(x), scaled by b·d/n so that it stays
  // finite up to the poles. On the surface |y/b|^n = cos²θ and
  // ln|y/b| = (2/n) ln|cos θ|, so ∂/∂x of the powers is
  // (n'/n)(2/n)(c² ln|c| + s² ln|s|) · n, c² ln|c| → 0 as c → 0.
  const auto [c, s] = section_direction(theta);
  const Real n = section_exponent(x);
  const Real e = 2 - 2 / n;
  const Real b = half_breadth(x), d = depth(x);
  auto x_log_x = [](Real v) { return v == 0 ? 0.0 : v * v * std::log(std::abs(v)); };
  const Real shape = section_exponent_slope(x) / n * (2 / n) * (x_log_x(c) + x_log_x(s)) * b * d;
  const Vec3 grad(shape - c * c * half_breadth_slope(x) * d - s * s * depth_slope(x) * b,
                  std::copysign(std::pow(std::abs(c), e), c) * d, std::pow(std::abs(s), e) * b);
  return grad.normalized();
}

Real ShipHullForm::section_coefficient() const {
  return superellipse_section_coefficient(m_o.section_exponent);
}

Real ShipHullForm::volume() const {
  return m_o.block_coefficient * m_o.length * m_beam * m_o.draught;
}

Vec3 ShipHullForm::centre_of_buoyancy() const {
  // Section area A = 2 b d C_M, its centroid at depth d J / C_M.
  const Real cm = section_coefficient();
  const Real a_mid = m_beam * m_o.draught * cm;
  Real volume = a_mid * (m_x_aft - m_x_fore);
  Real x_moment = a_mid * 0.5 * (m_x_aft * m_x_aft - m_x_fore * m_x_fore);
  Real z_moment = volume * m_o.draught * depth_moment(m_o.section_exponent) / cm;
  // Each end as two pieces, full depth then both falling, each integrated
  // toward its pole end (where the integrands are singular).
  const Real foot = m_o.forefoot_share * m_x_fore;
  const Real rise = m_o.stern_rise_share * (m_o.length - m_x_aft);
  const std::array<std::array<Real, 2>, 4> pieces = {{{m_x_fore, foot},
                                                      {foot, 0.0},
                                                      {m_x_aft, m_o.length - rise},
                                                      {m_o.length - rise, m_o.length}}};
  for (const auto& [from, to] : pieces) {
    auto x_of = [&](Real u) { return from + u * (to - from); };
    auto area = [&](Real u) {
      const Real x = x_of(u);
      return 2 * half_breadth(x) * depth(x) * superellipse_section_coefficient(section_exponent(x));
    };
    // Centroid depth of a half superellipse: d J(n) / C(n).
    auto centroid_depth = [&](Real u) {
      const Real x = x_of(u), n = section_exponent(x);
      return depth(x) * depth_moment(n) / superellipse_section_coefficient(n);
    };
    const Real span = std::abs(to - from);
    volume += span * integrate_to_pole(area);
    x_moment += span * integrate_to_pole([&](Real u) { return x_of(u) * area(u); });
    z_moment += span * integrate_to_pole([&](Real u) { return area(u) * centroid_depth(u); });
  }
  return {x_moment / volume, 0.0, z_moment / volume};
}

std::string ShipHullForm::describe() const {
  std::ostringstream d;
  d.precision(4);
  d << "hull: parametric full-form ship, L = " << m_o.length << " m, B = " << m_beam
    << " m, T = " << m_o.draught << " m, C_B = " << m_o.block_coefficient
    << ", C_M = " << section_coefficient() << " (section exponent " << m_o.section_exponent
    << "), parallel midbody " << m_x_fore << " .. " << m_x_aft << " m, bow exponent "
    << m_o.bow_exponent << " (forefoot " << m_o.forefoot_share * m_x_fore << " m), stern exponent "
    << m_o.stern_exponent << " (rise " << m_o.stern_rise_share * (m_o.length - m_x_aft)
    << " m), volume " << volume() << " m^3 (" << volume() * m_o.density / 1000 << " t at "
    << m_o.density << " kg/m^3)";
  return d.str();
}

}  // namespace oversea
