#include "grids/RadiusProfile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real pi = std::numbers::pi;

// φ intervals of the spheroid's arc-length table. With 5-point Gauss–Legendre
// per interval the table is exact to round-off for axis ratios up to ~50.
constexpr int k_spheroid_intervals = 1024;

// 5-point Gauss–Legendre rule on [−1, 1].
constexpr std::array<Real, 5> k_gl_nodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<Real, 5> k_gl_weights = {0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};

template <class F>
Real gauss_legendre(F&& f, Real lo, Real hi) {
  const Real half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
  Real sum = 0;
  for (int q = 0; q < 5; ++q)
    sum += k_gl_weights[q] * f(mid + half * k_gl_nodes[q]);
  return half * sum;
}

}  // namespace

RadiusProfile RadiusProfile::spheroid(Real a, Real b, Real x_centre) {
  if (!(std::isfinite(a) && a > 0 && std::isfinite(b) && b > 0 && std::isfinite(x_centre))) {
    std::ostringstream m;
    m << "radius profile 'spheroid': semi-axes a (" << a << ") and b (" << b
      << ") must be positive and x_centre (" << x_centre << ") finite";
    throw InputError(m.str());
  }
  RadiusProfile p;
  p.m_kind = Kind::spheroid;
  p.m_a = a;
  p.m_b = b;
  p.m_x_centre = x_centre;
  p.m_phi_step = pi / k_spheroid_intervals;
  p.m_s.assign(k_spheroid_intervals + 1, 0.0);
  auto speed = [&p](Real phi) { return p.spheroid_speed(phi); };
  for (int k = 0; k < k_spheroid_intervals; ++k) {
    p.m_s[k + 1] = p.m_s[k] + gauss_legendre(speed, k * p.m_phi_step, (k + 1) * p.m_phi_step);
  }
  p.m_length = p.m_s.back();
  return p;
}

RadiusProfile RadiusProfile::table(std::vector<Real> x, std::vector<Real> r) {
  const std::string where = "radius profile 'table': ";
  std::ostringstream m;
  if (x.size() != r.size()) {
    m << where << "x has " << x.size() << " samples but r has " << r.size();
    throw InputError(m.str());
  }
  if (x.size() < 3) {
    m << where << "needs at least 3 samples (nose, body, tail), got " << x.size();
    throw InputError(m.str());
  }
  const std::size_t last = x.size() - 1;
  for (std::size_t i = 0; i <= last; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(r[i])) {
      m << where << "sample " << i << " is not finite";
      throw InputError(m.str());
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      m << where << "x must increase strictly, but x[" << i << "] = " << x[i] << " <= x[" << i - 1
        << "] = " << x[i - 1];
      throw InputError(m.str());
    }
    if ((i == 0 || i == last) && r[i] != 0) {
      m << where << "r must be 0 at the " << (i == 0 ? "nose" : "tail") << ", but r[" << i
        << "] = " << r[i];
      throw InputError(m.str());
    }
    if (i != 0 && i != last && !(r[i] > 0)) {
      m << where << "r must be positive between nose and tail, but r[" << i << "] = " << r[i];
      throw InputError(m.str());
    }
  }
  RadiusProfile p;
  p.m_kind = Kind::table;
  p.m_s.assign(x.size(), 0.0);
  for (std::size_t i = 0; i < last; ++i) {
    p.m_s[i + 1] = p.m_s[i] + std::hypot(x[i + 1] - x[i], r[i + 1] - r[i]);
  }
  p.m_length = p.m_s.back();
  p.m_x = std::move(x);
  p.m_r = std::move(r);
  return p;
}

Real RadiusProfile::x_nose() const {
  return m_kind == Kind::spheroid ? m_x_centre - m_a : m_x.front();
}

Real RadiusProfile::x_tail() const {
  return m_kind == Kind::spheroid ? m_x_centre + m_a : m_x.back();
}

Real RadiusProfile::radius(Real x) const {
  if (x <= x_nose() || x >= x_tail())
    return 0.0;
  if (m_kind == Kind::spheroid) {
    const Real u = (x - m_x_centre) / m_a;
    return m_b * std::sqrt(std::max(0.0, 1 - u * u));
  }
  const std::size_t i = std::upper_bound(m_x.begin(), m_x.end(), x) - m_x.begin() - 1;
  const Real w = (x - m_x[i]) / (m_x[i + 1] - m_x[i]);
  return (1 - w) * m_r[i] + w * m_r[i + 1];
}

Real RadiusProfile::spheroid_speed(Real phi) const {
  const Real s = std::sin(phi), c = std::cos(phi);
  return std::sqrt(m_a * m_a * s * s + m_b * m_b * c * c);
}

Real RadiusProfile::spheroid_phi(Real s) const {
  // Bracket in the arc-length table, then Newton on
  // S(φ) = m_s[k] + ∫_{φ_k}^{φ} |c'| dφ' − s, whose derivative is |c'(φ)| > 0.
  const std::size_t k = std::min<std::size_t>(
      std::upper_bound(m_s.begin(), m_s.end(), s) - m_s.begin() - 1, k_spheroid_intervals - 1);
  const Real phi_k = k * m_phi_step;
  Real phi = phi_k + m_phi_step * (s - m_s[k]) / (m_s[k + 1] - m_s[k]);
  auto speed = [this](Real p) { return spheroid_speed(p); };
  for (int it = 0; it < 8; ++it) {
    const Real f = m_s[k] + gauss_legendre(speed, phi_k, phi) - s;
    const Real step = f / spheroid_speed(phi);
    phi = std::clamp(phi - step, phi_k, phi_k + m_phi_step);
    if (std::abs(step) < 1e-15)
      break;
  }
  return phi;
}

std::size_t RadiusProfile::table_segment(Real s) const {
  const std::size_t i = std::upper_bound(m_s.begin(), m_s.end(), s) - m_s.begin();
  return std::clamp<std::size_t>(i, 1, m_s.size() - 1) - 1;
}

Eigen::Vector2d RadiusProfile::point(Real s) const {
  s = std::clamp(s, 0.0, m_length);
  if (s == 0)
    return {x_nose(), 0.0};
  if (s == m_length)
    return {x_tail(), 0.0};
  if (m_kind == Kind::spheroid) {
    const Real phi = spheroid_phi(s);
    return {m_x_centre - m_a * std::cos(phi), m_b * std::sin(phi)};
  }
  const std::size_t i = table_segment(s);
  const Real w = (s - m_s[i]) / (m_s[i + 1] - m_s[i]);
  return {(1 - w) * m_x[i] + w * m_x[i + 1], (1 - w) * m_r[i] + w * m_r[i + 1]};
}

Eigen::Vector2d RadiusProfile::normal(Real s) const {
  // The outward normal is the tangent (nose → tail) turned by +90° in the
  // (x, r) plane: (n_x, n_r) = (−t_r, t_x).
  if (s <= 0)
    return {-1.0, 0.0};
  if (s >= m_length)
    return {1.0, 0.0};
  if (m_kind == Kind::spheroid) {
    const Real phi = spheroid_phi(s);
    return Eigen::Vector2d(-m_b * std::cos(phi), m_a * std::sin(phi)).normalized();
  }
  auto segment_normal = [this](std::size_t i) {
    return Eigen::Vector2d(-(m_r[i + 1] - m_r[i]), m_x[i + 1] - m_x[i]).normalized();
  };
  const std::size_t i = table_segment(s);
  const Real tolerance = 1e-12 * m_length;
  if (i > 0 && s - m_s[i] <= tolerance) {
    return (segment_normal(i - 1) + segment_normal(i)).normalized();
  }
  if (i + 2 < m_s.size() && m_s[i + 1] - s <= tolerance) {
    return (segment_normal(i) + segment_normal(i + 1)).normalized();
  }
  return segment_normal(i);
}

Real RadiusProfile::exact_volume() const {
  if (m_kind == Kind::spheroid)
    return 4.0 / 3.0 * pi * m_a * m_b * m_b;
  Real v = 0;
  for (std::size_t i = 0; i + 1 < m_x.size(); ++i) {
    const Real r0 = m_r[i], r1 = m_r[i + 1];
    v += pi / 3.0 * (m_x[i + 1] - m_x[i]) * (r0 * r0 + r0 * r1 + r1 * r1);
  }
  return v;
}

Real RadiusProfile::exact_area() const {
  if (m_kind == Kind::table) {
    Real area = 0;
    for (std::size_t i = 0; i + 1 < m_x.size(); ++i) {
      area += pi * (m_r[i] + m_r[i + 1]) * (m_s[i + 1] - m_s[i]);
    }
    return area;
  }
  const Real a = m_a, b = m_b;
  if (a > b) {  // prolate
    const Real e = std::sqrt(1 - (b * b) / (a * a));
    if (e > 1e-8)
      return 2 * pi * b * b * (1 + a / (b * e) * std::asin(e));
  } else if (a < b) {  // oblate
    const Real e = std::sqrt(1 - (a * a) / (b * b));
    if (e > 1e-8)
      return 2 * pi * b * b * (1 + (1 - e * e) / e * std::atanh(e));
  }
  return 4 * pi * a * b;  // sphere (to O(e²) ≈ 1e-16 below the thresholds)
}

std::string RadiusProfile::describe() const {
  std::ostringstream out;
  if (m_kind == Kind::spheroid) {
    out << "spheroid a = " << m_a << " m, b = " << m_b << " m, centre x = " << m_x_centre << " m";
  } else {
    out << "table of " << m_x.size() << " samples (piecewise linear), x in [" << x_nose() << ", "
        << x_tail() << "] m";
  }
  out << ", meridian length " << m_length << " m";
  return out.str();
}

}  // namespace oversea
