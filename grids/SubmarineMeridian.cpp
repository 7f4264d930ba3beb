#include "grids/SubmarineMeridian.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/Error.hpp"

namespace oversea {
namespace {

const std::string k_where = "submarine hull: ";

void check_in(const char* key, Real value, Real low, Real high, const char* why) {
  if (!(std::isfinite(value) && value >= low && value <= high)) {
    std::ostringstream m;
    m << k_where << key << " (" << value << ") must be in [" << low << ", " << high << "]" << why;
    throw InputError(m.str());
  }
}

void check_positive(const char* key, Real value, const char* unit) {
  if (!(std::isfinite(value) && value > 0)) {
    std::ostringstream m;
    m << k_where << key << " (" << value << unit << ") must be positive";
    throw InputError(m.str());
  }
}

void validate(const SubmarineMeridianOptions& o) {
  check_positive("length", o.length, " m");
  check_positive("length_to_diameter", o.length_to_diameter, "");
  check_positive("nose_fraction", o.nose_fraction, "");
  check_positive("tail_fraction", o.tail_fraction, "");
  if (!(o.nose_fraction + o.tail_fraction <= 1)) {
    std::ostringstream m;
    m << k_where << "nose_fraction + tail_fraction (" << o.nose_fraction << " + " << o.tail_fraction
      << " = " << o.nose_fraction + o.tail_fraction
      << ") must be at most 1: nose and tail would be longer than the hull";
    throw InputError(m.str());
  }
  check_in("nose_exponent", o.nose_exponent, 1.5, 6.0,
           " (toward 1 the nose becomes pointed, above 6 nearly a flat disc)");
  check_in("tail_exponent", o.tail_exponent, 1.5, 6.0,
           " (toward 1 the tail becomes a cone with a kink at the midbody, above 6 nearly a "
           "flat end)");
  if (!(std::isfinite(o.tail_cap_fraction) && o.tail_cap_fraction > 0 &&
        o.tail_cap_fraction <= 0.5)) {
    std::ostringstream m;
    m << k_where << "tail_cap_fraction (" << o.tail_cap_fraction
      << ") must be in (0, 0.5]: the cap starts where the tail radius is this fraction of "
         "the midbody radius";
    throw InputError(m.str());
  }
  if (o.samples_per_segment < 4) {
    throw InputError(k_where + "samples_per_segment (" + std::to_string(o.samples_per_segment) +
                     ") must be at least 4");
  }
}

// √(1 + s²) − s for s ≥ 0, without the cancellation at large s.
Real sqrt1p_minus(Real s) {
  return 1 / (std::sqrt(1 + s * s) + s);
}

}  // namespace

SubmarineTailCap submarine_tail_cap(const SubmarineMeridianOptions& o) {
  validate(o);
  const Real r_max = 0.5 * o.length / o.length_to_diameter;
  const Real tail_length = o.tail_fraction * o.length;
  const Real m = o.tail_exponent;
  SubmarineTailCap cap;
  cap.joint_radius = o.tail_cap_fraction * r_max;
  const Real eta_j = std::pow(1 - o.tail_cap_fraction, 1 / m);
  // The tail slope at the joint is −c/Λ. The sphere tangent there has its centre
  // where the normal meets the axis, x_j − r_j·c/Λ, and radius r_j·√(1 + (c/Λ)²),
  // so the pole lies tail_extent(Λ) = Λ·η_j + r_j·(√(1 + (c/Λ)²) − c/Λ) behind
  // the midbody. That rises strictly from 0 (Λ → 0) without bound, and is at
  // least Λ·η_j, so bisection on (0, tail_length/η_j] finds the one root.
  const Real c = r_max * m * std::pow(eta_j, m - 1);
  auto tail_extent = [&](Real lambda) {
    return lambda * eta_j + cap.joint_radius * sqrt1p_minus(c / lambda);
  };
  Real lo = 0, hi = tail_length / eta_j;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    if (tail_extent(mid) < tail_length) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const Real lambda = 0.5 * (lo + hi);
  const Real slope = c / lambda;  // −dr/dx at the joint
  cap.cone_length = lambda;
  cap.joint_x = o.length - tail_length + lambda * eta_j;
  cap.centre_x = cap.joint_x - cap.joint_radius * slope;
  cap.sphere_radius = cap.joint_radius * std::sqrt(1 + slope * slope);
  return cap;
}

RadiusProfile submarine_meridian(const SubmarineMeridianOptions& o) {
  const SubmarineTailCap cap = submarine_tail_cap(o);  // validates o
  const int n = o.samples_per_segment;
  const Real r_max = 0.5 * o.length / o.length_to_diameter;
  const Real nose_length = o.nose_fraction * o.length;
  const Real tail_start = o.length - o.tail_fraction * o.length;
  const Real eta_j = (cap.joint_x - tail_start) / cap.cone_length;

  std::vector<Real> x, r;
  x.reserve(3 * n + 3);
  r.reserve(3 * n + 3);
  for (int i = 0; i <= n; ++i) {  // nose, clustered to the pole
    const Real u = static_cast<Real>(i) / n;
    const Real xi = 1 - std::pow(u, o.nose_exponent);  // 1 − x/L_nose
    x.push_back(nose_length * (1 - xi));
    r.push_back(i == n ? r_max : r_max * std::pow(1 - xi * xi, 1 / o.nose_exponent));
  }
  // The midbody is one straight segment, absent when nose and tail meet.
  const int first_tail = tail_start > nose_length ? 0 : 1;
  for (int i = first_tail; i < n; ++i) {  // tail, uniformly in η, up to the joint
    const Real eta = eta_j * i / n;
    x.push_back(tail_start + cap.cone_length * eta);
    r.push_back(r_max * (1 - std::pow(eta, o.tail_exponent)));
  }
  // Cap, from the joint to the pole, uniformly in the sphere's polar angle.
  const Real theta_j = std::atan2(cap.joint_radius, cap.joint_x - cap.centre_x);
  for (int i = 0; i < n; ++i) {
    const Real theta = theta_j * (n - i) / n;
    x.push_back(cap.centre_x + cap.sphere_radius * std::cos(theta));
    r.push_back(cap.sphere_radius * std::sin(theta));
  }
  x.push_back(o.length);
  r.push_back(0.0);
  r.front() = 0.0;
  return RadiusProfile::table(std::move(x), std::move(r));
}

}  // namespace oversea
