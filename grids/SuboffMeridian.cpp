#include "grids/SuboffMeridian.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/Error.hpp"

namespace oversea {
namespace {

// Groves et al. (1989) Table 1, in feet. The report prints the segment ends
// rounded to six decimals; they are whole or quarter inches (3.333333 ft =
// 40 in = 10/3 ft, 13.979167 ft = 167.75 in = 671/48 ft, 14.291667 ft =
// 171.5 in = 343/24 ft; the cap's 44.733333 = 3.2 · 671/48 = 671/15). We use
// the exact fractions so that the segments meet exactly and the cap closes
// exactly at the tail pole; they differ from the printed values by < 5e-7 ft.
constexpr Real k_foot = 0.3048;                     // [m]
constexpr Real k_r_max = 5.0 / 6.0;                 // max radius, printed 0.8333333
constexpr Real k_bow_end = 10.0 / 3.0;              // forebody length, printed 3.333333
constexpr Real k_afterbody_length = 10.0 / 3.0;     // denominator of ξ, printed 3.333333
constexpr Real k_aft_perpendicular = 671.0 / 48.0;  // printed 13.979167
constexpr Real k_cap_length = 5.0 / 16.0;           // 0.3125 (1/3.2)
constexpr Real k_overall = k_aft_perpendicular + k_cap_length;  // 343/24, printed 14.291667
constexpr Real k_midbody_end = k_aft_perpendicular - k_afterbody_length;  // printed 10.645833

// Bow coefficients, and the afterbody's tail radius ratio and shape constants.
constexpr Real k_cb1 = 1.126395101, k_cb2 = 0.442874707;
constexpr Real k_rh = 0.1175, k_k0 = 10.0, k_k1 = 44.6244;

// Exponent of the nose mapping x = L_bow · u^p: the bow bracket is linear in x
// at the pole, so r ∝ x^(1/2.1) there, and p = 2.1 makes r nearly linear in u.
constexpr Real k_bow_mapping = 2.1;

void check_scale(Real scale) {
  if (!(std::isfinite(scale) && scale > 0)) {
    std::ostringstream m;
    m << "SUBOFF hull: scale (" << scale
      << ") must be positive (1 = the 4.356 m model, 24 = full scale)";
    throw InputError(m.str());
  }
}

// Radius [ft] at x [ft], Groves et al. (1989) Table 1.
Real radius_ft(Real x) {
  if (x <= 0 || x >= k_overall)
    return 0.0;
  if (x < k_bow_end) {
    const Real a = 0.3 * x - 1;
    const Real a3 = a * a * a, a4 = a3 * a;
    const Real bracket = k_cb1 * x * a4 + k_cb2 * x * x * a3 + 1 - a4 * (1.2 * x + 1);
    return k_r_max * std::pow(std::max(0.0, bracket), 1 / 2.1);
  }
  if (x <= k_midbody_end)
    return k_r_max;
  if (x <= k_aft_perpendicular) {
    const Real xi = (k_aft_perpendicular - x) / k_afterbody_length;
    const Real rh2 = k_rh * k_rh, rhk0 = k_rh * k_k0;
    const Real c3 = 20 - 20 * rh2 - 4 * rhk0 - k_k1 / 3;
    const Real c4 = -45 + 45 * rh2 + 6 * rhk0 + k_k1;
    const Real c5 = 36 - 36 * rh2 - 4 * rhk0 - k_k1;
    const Real c6 = -10 + 10 * rh2 + rhk0 + k_k1 / 3;
    const Real bracket = rh2 + xi * xi * (rhk0 + xi * (c3 + xi * (c4 + xi * (c5 + xi * c6))));
    return k_r_max * std::sqrt(std::max(0.0, bracket));
  }
  // Cap: an ellipse centred on the aft perpendicular, 1 − (3.2x − 44.733333)².
  const Real u = (x - k_aft_perpendicular) / k_cap_length;
  return k_rh * k_r_max * std::sqrt(std::max(0.0, 1 - u * u));
}

}  // namespace

Real suboff_length(Real scale) {
  check_scale(scale);
  return k_overall * k_foot * scale;
}

Real suboff_radius(Real x, Real scale) {
  check_scale(scale);
  const Real to_metres = k_foot * scale;
  return radius_ft(x / to_metres) * to_metres;
}

RadiusProfile suboff_meridian(Real scale, int samples_per_segment) {
  check_scale(scale);
  if (samples_per_segment < 4) {
    throw InputError("SUBOFF hull: samples_per_segment (" + std::to_string(samples_per_segment) +
                     ") must be at least 4");
  }
  const int n = samples_per_segment;
  std::vector<Real> x_ft;
  x_ft.reserve(3 * n + 2);
  for (int i = 0; i < n; ++i)  // bow, clustered to the nose pole
    x_ft.push_back(k_bow_end * std::pow(static_cast<Real>(i) / n, k_bow_mapping));
  // The midbody is straight: one segment from k_bow_end to k_midbody_end.
  x_ft.push_back(k_bow_end);
  for (int i = 0; i <= n; ++i)  // afterbody, uniformly in ξ
    x_ft.push_back(k_midbody_end + k_afterbody_length * i / n);
  // Cap: uniform in the ellipse's angle, so samples crowd toward the tail pole
  // where r ∝ √(x_tail − x).
  for (int i = 1; i < n; ++i)
    x_ft.push_back(k_aft_perpendicular + k_cap_length * std::sin(0.5 * std::numbers::pi * i / n));
  x_ft.push_back(k_overall);

  const Real to_metres = k_foot * scale;
  std::vector<Real> x(x_ft.size()), r(x_ft.size());
  for (std::size_t i = 0; i < x_ft.size(); ++i) {
    x[i] = x_ft[i] * to_metres;
    r[i] = radius_ft(x_ft[i]) * to_metres;
  }
  r.front() = r.back() = 0.0;  // the poles, exactly
  return RadiusProfile::table(std::move(x), std::move(r));
}

}  // namespace oversea
