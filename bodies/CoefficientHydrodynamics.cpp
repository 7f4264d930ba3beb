#include "bodies/CoefficientHydrodynamics.hpp"

#include <array>
#include <cmath>
#include <tuple>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

// Variables of the terms: s = [u v w p q r] (0–5), ṡ (6–11), |u| (12), c = √(v²+w²) (13).
enum Var { u, v, w, p, q, r, ud, vd, wd, pd, qd, rd, abs_u, cross, n_vars };

// Powers of L each variable brings (prime system): p, q, r and u̇, v̇, ẇ one;
// ṗ, q̇, ṙ two.
constexpr std::array<int, n_vars> length_power = {0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 0, 0};

struct TermSpec {
  const char* name;
  int row;
  int a, b;  // b = -1: single factor
};

constexpr std::array<TermSpec, 42> specs = {{
    {"X_udot", 0, ud, -1},   {"X_uu", 0, u, abs_u},   {"X_vv", 0, v, v},
    {"X_ww", 0, w, w},       {"X_qq", 0, q, q},       {"X_rr", 0, r, r},
    {"X_vr", 0, v, r},       {"X_wq", 0, w, q},       {"Y_vdot", 1, vd, -1},
    {"Y_pdot", 1, pd, -1},   {"Y_rdot", 1, rd, -1},   {"Y_star", 1, u, u},
    {"Y_v", 1, u, v},        {"Y_p", 1, u, p},        {"Y_r", 1, u, r},
    {"Y_v|v|", 1, v, cross}, {"Z_wdot", 2, wd, -1},   {"Z_qdot", 2, qd, -1},
    {"Z_star", 2, u, u},     {"Z_w", 2, u, w},        {"Z_q", 2, u, q},
    {"Z_w|w|", 2, w, cross}, {"K_vdot", 3, vd, -1},   {"K_pdot", 3, pd, -1},
    {"K_rdot", 3, rd, -1},   {"K_star", 3, u, u},     {"K_v", 3, u, v},
    {"K_p", 3, u, p},        {"K_r", 3, u, r},        {"M_wdot", 4, wd, -1},
    {"M_qdot", 4, qd, -1},   {"M_star", 4, u, u},     {"M_w", 4, u, w},
    {"M_q", 4, u, q},        {"M_w|w|", 4, w, cross}, {"N_vdot", 5, vd, -1},
    {"N_pdot", 5, pd, -1},   {"N_rdot", 5, rd, -1},   {"N_v", 5, u, v},
    {"N_p", 5, u, p},        {"N_r", 5, u, r},        {"N_v|v|", 5, v, cross},
}};

const TermSpec* find_spec(const std::string& name) {
  for (const TermSpec& s : specs)
    if (s.row >= 0 && name == s.name)
      return &s;
  return nullptr;
}

using Vars = std::array<Real, n_vars>;

Vars variables(const Vec6& s, const Vec6& sdot) {
  Vars z{};
  for (int i = 0; i < 6; ++i) {
    z[static_cast<std::size_t>(i)] = s(i);
    z[static_cast<std::size_t>(6 + i)] = sdot(i);
  }
  z[abs_u] = std::abs(s(0));
  z[cross] = std::hypot(s(1), s(2));
  return z;
}

// ∂z_j/∂s for the velocity variables (c is not differentiable at v = w = 0,
// where its one-sided slopes are ±1; 0 is used there).
Vec6 gradient(int j, const Vec6& s) {
  Vec6 g = Vec6::Zero();
  if (j < 6) {
    g(j) = 1;
  } else if (j == abs_u) {
    g(0) = s(0) > 0 ? 1 : s(0) < 0 ? -1 : 0;
  } else if (j == cross) {
    const Real c = std::hypot(s(1), s(2));
    if (c > 0) {
      g(1) = s(1) / c;
      g(2) = s(2) / c;
    }
  }
  return g;
}

}  // namespace

std::vector<std::string> coefficient_names() {
  std::vector<std::string> names;
  for (const TermSpec& s : specs)
    if (s.row >= 0)
      names.emplace_back(s.name);
  return names;
}

void CoefficientHydrodynamicsOptions::validate() const {
  require_input(std::isfinite(density) && density > 0,
                "coefficient hydrodynamics: density must be positive [kg/m³], got " +
                    std::to_string(density));
  require_input(
      std::isfinite(length) && length > 0,
      "coefficient hydrodynamics: length must be positive [m], got " + std::to_string(length));
  for (const auto& [name, value] : coefficients) {
    require_input(find_spec(name) != nullptr, "coefficient hydrodynamics: unknown coefficient '" +
                                                  name + "'" +
                                                  did_you_mean(name, coefficient_names()));
    require_input(std::isfinite(value), "coefficient hydrodynamics: coefficient " + name +
                                            " must be finite, got " + std::to_string(value));
  }
}

CoefficientHydrodynamics::CoefficientHydrodynamics(const CoefficientHydrodynamicsOptions& options)
    : m_options(options) {
  m_options.validate();
  for (const auto& [name, value] : m_options.coefficients) {
    if (value == 0)
      continue;
    const TermSpec& s = *find_spec(name);
    int k = 2 + (s.row >= 3 ? 1 : 0) + length_power[static_cast<std::size_t>(s.a)];
    if (s.b >= 0)
      k += length_power[static_cast<std::size_t>(s.b)];
    const Real scale = 0.5 * m_options.density * std::pow(m_options.length, k) * value;
    if (s.b < 0)
      m_added_mass(s.row, s.a - 6) -= scale;  // acceleration term: −∂F/∂ṡ
    else
      m_terms.push_back({s.row, s.a, s.b, scale});
  }
}

Real CoefficientHydrodynamics::coefficient(const std::string& name) const {
  require_input(find_spec(name) != nullptr, "coefficient hydrodynamics: unknown coefficient '" +
                                                name + "'" +
                                                did_you_mean(name, coefficient_names()));
  const auto it = m_options.coefficients.find(name);
  return it == m_options.coefficients.end() ? 0 : it->second;
}

Vec6 CoefficientHydrodynamics::velocity_load(const Vec6& velocity) const {
  const Vars z = variables(velocity, Vec6::Zero());
  Vec6 f = Vec6::Zero();
  for (const Term& t : m_terms)
    f(t.row) += t.scale * z[static_cast<std::size_t>(t.a)] * z[static_cast<std::size_t>(t.b)];
  return f;
}

Real CoefficientHydrodynamics::roll_orientation_derivative(Real incidence) const {
  // Central difference: every velocity term is quadratic in the speed, so at
  // unit speed K / (½ρL³) is K'.
  const Real h = 1e-4;
  const Real k_plus = velocity_load(translation_direction(incidence, h))(3);
  const Real k_minus = velocity_load(translation_direction(incidence, -h))(3);
  const Real l = m_options.length;
  return (k_plus - k_minus) / (2 * h) / (0.5 * m_options.density * l * l * l);
}

Vec6 CoefficientHydrodynamics::load(const BodyState& state) const {
  return velocity_load(state.velocity) - m_added_mass * state.acceleration;
}

LoadFunction CoefficientHydrodynamics::load_function() const {
  return [model = *this](Real, const BodyState& state) { return model.load(state); };
}

HydrodynamicDerivatives CoefficientHydrodynamics::derivatives(const Vec6& velocity) const {
  const Vars z = variables(velocity, Vec6::Zero());
  HydrodynamicDerivatives d;
  d.added_mass = m_added_mass;
  for (const Term& t : m_terms) {
    const Vec6 grad = gradient(t.a, velocity) * z[static_cast<std::size_t>(t.b)] +
                      z[static_cast<std::size_t>(t.a)] * gradient(t.b, velocity);
    d.damping.row(t.row) += t.scale * grad.transpose();
  }
  return d;
}

std::map<std::string, Real> with_mirrored_horizontal_plane(std::map<std::string, Real> c) {
  // (horizontal name, vertical name, sign)
  static const std::array<std::tuple<const char*, const char*, Real>, 13> mirror = {{
      {"Y_v", "Z_w", 1},
      {"Y_r", "Z_q", -1},
      {"Y_vdot", "Z_wdot", 1},
      {"Y_rdot", "Z_qdot", -1},
      {"Y_v|v|", "Z_w|w|", 1},
      {"N_v", "M_w", -1},
      {"N_r", "M_q", 1},
      {"N_vdot", "M_wdot", -1},
      {"N_rdot", "M_qdot", 1},
      {"N_v|v|", "M_w|w|", -1},
      {"X_vv", "X_ww", 1},
      {"X_rr", "X_qq", 1},
      {"X_vr", "X_wq", -1},
  }};
  for (const auto& [horizontal, vertical, sign] : mirror) {
    const auto it = c.find(vertical);
    if (it != c.end() && c.find(horizontal) == c.end())
      c[horizontal] = sign * it->second;
  }
  return c;
}

}  // namespace oversea
