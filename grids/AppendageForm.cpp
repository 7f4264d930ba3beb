#include "grids/AppendageForm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/Error.hpp"
#include "grids/GaussLegendre.hpp"

namespace oversea {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr int k_side_samples = 2048;
constexpr int k_edge_samples = 128;
constexpr int k_flat_samples = 64;

void validate(const AppendageFormOptions& o) {
  std::ostringstream m;
  auto positive = [](Real v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.chord)) {
    m << "chord (" << o.chord << " m) must be positive";
  } else if (!(o.thickness_ratio >= 0.04 && o.thickness_ratio <= 0.4)) {
    m << "thickness_ratio (" << o.thickness_ratio << ") must lie in [0.04, 0.4]";
  } else if (!positive(o.span)) {
    m << "span (" << o.span << " m) must be positive";
  } else if (!(o.taper_axis >= 0 && o.taper_axis <= 1)) {
    m << "taper_axis (" << o.taper_axis << ") must lie in [0, 1] (0 leading edge, 1 trailing edge)";
  } else if (!(o.taper >= 0.2 && o.taper <= 1.5)) {
    m << "taper (" << o.taper << ") must lie in [0.2, 1.5]";
  } else if (!(std::isfinite(o.tip_cap) && o.tip_cap >= 0 && o.tip_cap < o.span)) {
    m << "tip_cap (" << o.tip_cap << " m) must be 0 (half the tip's thickness) or positive and "
      << "below the span (" << o.span << " m)";
  } else if (!(std::isfinite(o.root_depth) && o.root_depth >= 0)) {
    m << "root_depth (" << o.root_depth << " m) must be 0 or positive";
  } else if (!(o.trailing_edge_radius >= 1e-4 && o.trailing_edge_radius <= 0.02)) {
    m << "trailing_edge_radius (" << o.trailing_edge_radius
      << " of the chord) must lie in [0.0001, 0.02]";
  } else {
    return;
  }
  throw InputError(m.str());
}

SectionThickness section_of(const AppendageFormOptions& o) {
  switch (o.profile) {
    case SectionProfile::suboff_sail:
      return SectionThickness::suboff_sail();
    case SectionProfile::suboff_fin:
      return SectionThickness::suboff_fin();
    case SectionProfile::naca:
      break;
  }
  return SectionThickness::naca(o.thickness_ratio);
}

// Radius of the circle tangent to the section at x and centred on the chord
// line, the foot of the normal there.
Real tangent_radius(const SectionThickness& section, Real x) {
  const Real y = section.half_thickness(x), slope = section.slope(x);
  return y * std::sqrt(1 + slope * slope);
}

}  // namespace

AppendageForm::AppendageForm(const AppendageFormOptions& options)
    : m_o(options), m_section(SectionThickness::naca(0.2)) {
  validate(m_o);
  m_section = section_of(m_o);
  const Real t = m_section.thickness_ratio();
  m_tip_cap = m_o.tip_cap > 0 ? m_o.tip_cap : 0.5 * t * m_o.chord * m_o.taper;
  if (!(m_tip_cap < m_o.span)) {
    std::ostringstream m;
    m << "the tip cap (half the tip's thickness, " << m_tip_cap << " m) must be below the span ("
      << m_o.span << " m); give a smaller tip_cap";
    throw InputError(m.str());
  }
  m_z_cap = m_o.span - m_tip_cap;
  if (!(2 * m_tip_cap < 0.5 * m_o.chord * taper(m_z_cap))) {
    std::ostringstream m;
    m << "tip_cap (" << m_tip_cap << " m) must be below a quarter of the chord at the cap ("
      << 0.25 * m_o.chord * taper(m_z_cap) << " m): the cap rounds the planform by its height";
    throw InputError(m.str());
  }
  m_root_cap = 0.5 * t * m_o.chord;
  m_z_root_end = -m_o.root_depth - m_root_cap;

  // Where the trailing-edge circle of the given radius touches the section:
  // the tangent radius falls to 0 at the closed edge, so bisect on [0.5, 1].
  const Real r = m_o.trailing_edge_radius;
  Real lo = 0.5, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (tangent_radius(m_section, mid) > r ? lo : hi) = mid;
  }
  const Real x_t = 0.5 * (lo + hi);
  const Real x_centre = x_t + m_section.half_thickness(x_t) * m_section.slope(x_t);
  m_x_tangent = x_t;
  m_x_centre = x_centre;
  const Real psi_t = std::atan2(1.0, -m_section.slope(x_t));
  const Real beta_t = std::acos(1 - 2 * x_t);

  // Points at x = (1 − cos β)/2, fine at both edges; the normal from the
  // slope, (−y', ±1), and exactly −x at the round leading edge.
  auto side = [&](Real beta, Real sign) {
    const Real x = 0.5 * (1 - std::cos(beta));
    m_points.emplace_back(x, sign * m_section.half_thickness(x));
    m_normals.push_back(beta == 0 ? Vec2(-1.0, 0.0) : Vec2(-m_section.slope(x), sign).normalized());
  };
  for (int q = 0; q < k_side_samples; ++q)  // −y side, leading edge first
    side(beta_t * q / k_side_samples, -1.0);
  for (int q = 0; q <= k_edge_samples; ++q) {  // round the trailing edge
    const Real psi = -psi_t + 2 * psi_t * q / k_edge_samples;
    m_points.emplace_back(x_centre + r * std::cos(psi), r * std::sin(psi));
    m_normals.emplace_back(std::cos(psi), std::sin(psi));
  }
  for (int q = k_side_samples - 1; q >= 1; --q)  // +y side back to the leading edge
    side(beta_t * q / k_side_samples, 1.0);

  Real y_max = 0;
  for (std::size_t q = 0; q < m_points.size(); ++q) {
    const Vec2& a = m_points[q];
    const Vec2& b = m_points[(q + 1) % m_points.size()];
    m_area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    if (q < static_cast<std::size_t>(k_side_samples) && -a.y() > y_max) {
      y_max = -a.y();
      m_thickest = static_cast<Index>(q);
    }
  }
  m_width = 2 * y_max;
  m_trailing_edge = m_points[static_cast<std::size_t>(samples() / 2)].x();
  // ∫ y² dx over the −y half, exact for y linear between samples.
  for (Index q = 0; q < samples() / 2; ++q) {
    const Vec2& a = m_points[static_cast<std::size_t>(q)];
    const Vec2& b = m_points[static_cast<std::size_t>(q + 1)];
    m_square_integral += (b.x() - a.x()) * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 3;
  }
  if (m_o.tip_cap_shape == TipCapShape::elliptic)
    m_kappa = m_tip_cap / (0.5 * m_width * m_o.chord * taper(m_z_cap));
}

AppendageForm::SideAt AppendageForm::lower_side_at(Real x) const {
  if (x <= 0)
    return {0.0, Vec2(-1.0, 0.0)};
  if (x <= m_x_tangent) {
    return {m_section.half_thickness(x), Vec2(-m_section.slope(x), -1.0).normalized()};
  }
  const Real r = m_o.trailing_edge_radius, dx = x - m_x_centre;
  if (dx >= r)
    return {0.0, Vec2(1.0, 0.0)};
  const Real y = std::sqrt(r * r - dx * dx);
  return {y, Vec2(dx / r, -y / r)};
}

Real AppendageForm::taper(Real z) const {
  return 1 + (m_o.taper - 1) * std::clamp(z / m_o.span, 0.0, 1.0);
}

Real AppendageForm::taper_slope(Real z) const {
  return z > 0 && z < m_o.span ? (m_o.taper - 1) / m_o.span : 0.0;
}

Real AppendageForm::cap_blend(Real z) const {
  if (z <= m_z_root_end || z >= m_o.span)
    return 0.0;
  Real s = 0;
  if (z > m_z_cap)
    s = (z - m_z_cap) / m_tip_cap;
  else if (z < -m_o.root_depth)
    s = (-m_o.root_depth - z) / m_root_cap;
  return std::sqrt(std::max(0.0, 1 - s * s));
}

Real AppendageForm::cap_blend_slope(Real z) const {
  if (z <= m_z_root_end || z >= m_o.span)
    return 0.0;
  if (z > m_z_cap) {
    const Real s = (z - m_z_cap) / m_tip_cap;
    return -s / (m_tip_cap * std::sqrt(1 - s * s));
  }
  if (z < -m_o.root_depth) {
    const Real s = (-m_o.root_depth - z) / m_root_cap;
    return s / (m_root_cap * std::sqrt(1 - s * s));
  }
  return 0.0;
}

Real AppendageForm::half_flat(Real z) const {
  // The chord at the cap's start less the cap's height at each edge.
  const bool tip = z > 0.5 * (m_z_cap - m_o.root_depth);
  const Real chord = m_o.chord * (tip ? taper(m_z_cap) : 1.0);
  const Real height = tip ? m_tip_cap : m_root_cap;
  return 0.5 * (1 - 2 * height / chord);
}

Real AppendageForm::plan_taper(Real z) const {
  return on_elliptic_cap(z) ? taper(m_z_cap) : taper(z);
}

Real AppendageForm::section_length(Real z) const {
  const Real sigma = cap_blend(z);
  return m_o.chord * plan_taper(z) * (sigma + (1 - sigma) * 2 * half_flat(z));
}

Real AppendageForm::section_thickness(Real z) const {
  return m_o.chord * plan_taper(z) * cap_blend(z) * m_width;
}

std::vector<Real> AppendageForm::ring_samples() const {
  const Index n = samples(), low = m_thickest, high = n - m_thickest;
  std::vector<Real> r;
  auto outline = [&](Index from, Index to, Real shift) {
    for (Index q = from; q <= to; ++q)
      r.push_back(static_cast<Real>(q) + shift);
  };
  auto flat = [&](Real start) {
    for (int f = 1; f < k_flat_samples; ++f)
      r.push_back(start + static_cast<Real>(f) / k_flat_samples);
  };
  outline(0, low, 0.0);
  flat(static_cast<Real>(low));
  outline(low, high, 1.0);
  flat(static_cast<Real>(high) + 1);
  outline(high, n, 2.0);  // ends at ring_length(), the leading edge again
  return r;
}

AppendageForm::RingPoint AppendageForm::ring_point(Real r) const {
  const Real n = static_cast<Real>(samples());
  const Real low = static_cast<Real>(m_thickest), high = n - low;
  r -= ring_length() * std::floor(r / ring_length());
  if (r <= low)
    return {r, -1.0};
  if (r < low + 1)
    return {low, -1.0 + 2 * (r - low)};
  if (r <= high + 1)
    return {r - 1, 1.0};
  if (r < high + 2)
    return {high, 1.0 - 2 * (r - high - 1)};
  return {r - 2, -1.0};
}

AppendageForm::Between AppendageForm::between(Real q) const {
  const Index n = samples();
  const Real wrapped = q - n * std::floor(q / n);
  const Index i = std::min(static_cast<Index>(wrapped), n - 1);
  return {static_cast<std::size_t>(i), static_cast<std::size_t>((i + 1) % n), wrapped - i};
}

Eigen::Vector2d AppendageForm::outline_point(Real q) const {
  const Between b = between(q);
  return (1 - b.w) * m_points[b.i] + b.w * m_points[b.next];
}

Eigen::Vector2d AppendageForm::outline_normal(Real q) const {
  const Between b = between(q);
  return ((1 - b.w) * m_normals[b.i] + b.w * m_normals[b.next]).normalized();
}

Eigen::Vector2d AppendageForm::plan_point(Real z, const RingPoint& rp) const {
  const Real sigma = cap_blend(z);
  const Vec2 mid(0.5, 0.0), axis(m_o.taper_axis * m_trailing_edge, 0.0);
  const Vec2 flat(0.5 + rp.l * half_flat(z), 0.0);
  return axis + plan_taper(z) * ((mid - axis) + sigma * (outline_point(rp.q) - mid) +
                                 (1 - sigma) * (flat - mid));
}

Vec3 AppendageForm::point(Real z, Real r) const {
  const Vec2 p = plan_point(z, ring_point(r));
  if (!on_elliptic_cap(z))
    return {m_o.chord * p.x(), m_o.chord * p.y(), z};
  // Lifted onto the cap, s = κ√(Y² − a²) above its base, with Y the base
  // section's half-thickness under the point (the base is the outline
  // scaled by its taper about the axis).
  const Real lambda = taper(m_z_cap), axis = m_o.taper_axis * m_trailing_edge;
  const Real y = lambda * lower_side_at(axis + (p.x() - axis) / lambda).half_thickness;
  const Real s = m_kappa * std::sqrt(std::max(0.0, y * y - p.y() * p.y()));
  return {m_o.chord * p.x(), m_o.chord * p.y(), m_z_cap + m_o.chord * s};
}

Vec3 AppendageForm::normal(Real z, Real r) const {
  if (z <= m_z_root_end)
    return {0, 0, -1};
  if (on_elliptic_cap(z)) {
    // The gradient of a² + s²/κ² − Y(x)²: (−YY', a, s/κ²), with Y' = −m_x/|m_y|
    // from the side's normal m (finite where m_y vanishes, at the edges).
    const Vec3 p = point(z, r);
    const Real lambda = taper(m_z_cap), axis = m_o.taper_axis * m_trailing_edge;
    const SideAt side = lower_side_at(axis + (p.x() / m_o.chord - axis) / lambda);
    const Real y = m_o.chord * lambda * side.half_thickness, s = p.z() - m_z_cap;
    const Real my = std::abs(side.normal.y());
    return Vec3(y * side.normal.x(), p.y() * my, s * my / (m_kappa * m_kappa)).normalized();
  }
  if (z >= m_o.span)
    return {0, 0, 1};
  // The section's own normal m, and the surface's z-tangent (∂P/∂z, 1):
  // N ∝ (m, −m·∂P/∂z). The flat's point l is fixed on a cap, so with a the
  // taper's axis ∂P/∂z = c[λ'((½ − a) + σ(p − ½) + (1 − σ)(l − ½)) + λσ'(p − l)].
  const RingPoint rp = ring_point(r);
  const Real sigma = cap_blend(z);
  const Vec2 mid(0.5, 0.0), axis(m_o.taper_axis * m_trailing_edge, 0.0);
  const Vec2 p = outline_point(rp.q);
  const Vec2 flat(0.5 + rp.l * half_flat(z), 0.0);
  const Vec2 m = outline_normal(rp.q);
  const Vec2 dp = m_o.chord * (taper_slope(z) *
                                   ((mid - axis) + sigma * (p - mid) + (1 - sigma) * (flat - mid)) +
                               taper(z) * cap_blend_slope(z) * (p - flat));
  return Vec3(m.x(), m.y(), -m.dot(dp)).normalized();
}

Real AppendageForm::volume() const {
  // A(z) = c²λ²[σ²A + σ(1 − σ)ℓW] (the mixed area of the outline and the
  // flat ℓ is ℓ times the outline's width W). The caps with s = 1 − w²
  // (σ = w√(2 − w²), smooth in w) by 8-point Gauss–Legendre, the rest in
  // closed form.
  auto area = [&](Real z) {
    const Real sigma = cap_blend(z), lambda = taper(z);
    return lambda * lambda *
           (sigma * sigma * m_area + sigma * (1 - sigma) * 2 * half_flat(z) * m_width);
  };
  auto cap = [&](Real start, Real height, Real direction) {
    return gauss_legendre_8(
        [&](Real w) { return area(start + direction * height * (1 - w * w)) * 2 * w * height; },
        0.0, 1.0);
  };
  const Real taper_at_cap = taper(m_z_cap);
  // An elliptic cap: half-ellipses of area (π/2)κY² at every x.
  const Real tip = m_kappa > 0 ? 0.5 * std::numbers::pi * m_kappa * m_o.chord *
                                     std::pow(taper_at_cap, 3) * m_square_integral
                               : cap(m_z_cap, m_tip_cap, 1.0);
  const Real integral = cap(-m_o.root_depth, m_root_cap, -1.0) + m_o.root_depth * m_area +
                        m_z_cap * (1 + taper_at_cap + taper_at_cap * taper_at_cap) / 3 * m_area +
                        tip;
  return m_o.chord * m_o.chord * integral;
}

std::string AppendageForm::describe() const {
  std::ostringstream d;
  d.precision(4);
  d << "appendage: " << m_section.describe() << " section (t/c " << m_section.thickness_ratio()
    << "), chord " << m_o.chord << " m (taper " << m_o.taper << "), span " << m_o.span
    << " m to the tip (" << (m_kappa > 0 ? "elliptic cap, " : "cap ") << m_tip_cap
    << (m_kappa > 0 ? " m high at the thickest point" : " m") << "), root section "
    << m_o.root_depth << " m below the root plane then a " << m_root_cap
    << " m cap, trailing edge rounded to " << m_o.trailing_edge_radius << " c; volume " << volume()
    << " m^3";
  return d.str();
}

}  // namespace oversea
