#include "bodies/TabulatedMotion.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"

namespace oversea {

TabulatedMotion::TabulatedMotion(std::vector<TrajectorySample> samples) {
  const std::size_t n = samples.size();
  require_input(n >= 2, "tabulated trajectory needs at least 2 samples, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    const TrajectorySample& s = samples[i];
    require_input(std::isfinite(s.time) && s.position.allFinite() && std::isfinite(s.angles.yaw) &&
                      std::isfinite(s.angles.pitch) && std::isfinite(s.angles.roll),
                  "tabulated trajectory: sample " + std::to_string(i) + " is not finite");
    require_input(i == 0 || s.time > samples[i - 1].time,
                  "tabulated trajectory: times must increase strictly; sample " +
                      std::to_string(i) + " at t = " + std::to_string(s.time) + " s");
    m_times.push_back(s.time);
    Channels c;
    c << s.position, s.angles.yaw, s.angles.pitch, s.angles.roll;
    m_values.push_back(c);
  }
  // Slopes of the parabola through each point and its neighbours (one-sided
  // at the ends); a secant if there are only two points.
  m_slopes.resize(n);
  const auto secant = [&](std::size_t i) -> Channels {
    return (m_values[i + 1] - m_values[i]) / (m_times[i + 1] - m_times[i]);
  };
  const auto h = [&](std::size_t i) { return m_times[i + 1] - m_times[i]; };
  if (n == 2) {
    m_slopes[0] = m_slopes[1] = secant(0);
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i)
    m_slopes[i] = (h(i) * secant(i - 1) + h(i - 1) * secant(i)) / (h(i - 1) + h(i));
  m_slopes[0] = secant(0) + (secant(0) - secant(1)) * h(0) / (h(0) + h(1));
  m_slopes[n - 1] =
      secant(n - 2) + (secant(n - 2) - secant(n - 3)) * h(n - 2) / (h(n - 3) + h(n - 2));
}

BodyState TabulatedMotion::state_at(Real time) const {
  if (!(time >= m_times.front() && time <= m_times.back()))
    throw InputError("tabulated trajectory covers t = " + std::to_string(m_times.front()) + " … " +
                     std::to_string(m_times.back()) + " s; t = " + std::to_string(time) +
                     " s was requested");
  const auto it = std::upper_bound(m_times.begin(), m_times.end(), time);
  const std::size_t k =
      std::min<std::size_t>(static_cast<std::size_t>(it - m_times.begin()), m_times.size() - 1) - 1;
  const Real h = m_times[k + 1] - m_times[k];
  const Real s = (time - m_times[k]) / h;
  const Channels& f0 = m_values[k];
  const Channels& f1 = m_values[k + 1];
  const Channels& d0 = m_slopes[k];
  const Channels& d1 = m_slopes[k + 1];
  const Real s2 = s * s, s3 = s2 * s;
  const Channels f = (2 * s3 - 3 * s2 + 1) * f0 + (s3 - 2 * s2 + s) * h * d0 +
                     (-2 * s3 + 3 * s2) * f1 + (s3 - s2) * h * d1;
  const Channels df =
      (6 * s2 - 6 * s) / h * (f0 - f1) + (3 * s2 - 4 * s + 1) * d0 + (3 * s2 - 2 * s) * d1;
  const Channels ddf =
      (12 * s - 6) / (h * h) * (f0 - f1) + (6 * s - 4) / h * d0 + (6 * s - 2) / h * d1;

  const EulerAngles e{f(3), f(4), f(5)};
  const Real psi_d = df(3), th_d = df(4), phi_d = df(5);
  const Real psi_dd = ddf(3), th_dd = ddf(4), phi_dd = ddf(5);
  BodyState out;
  out.position = f.head<3>();
  out.attitude = quaternion_from_euler(e);
  const Mat3 r = out.attitude.toRotationMatrix();
  const Vec3 omega = body_rates_from_euler_rates(e, {psi_d, th_d, phi_d});
  const Vec3 v = r.transpose() * df.head<3>();
  // Derivative of body_rates_from_euler_rates along the path.
  const Real sphi = std::sin(e.roll), cphi = std::cos(e.roll);
  const Real sth = std::sin(e.pitch), cth = std::cos(e.pitch);
  const Vec3 omega_dot(phi_dd - psi_dd * sth - psi_d * th_d * cth,
                       th_dd * cphi - th_d * phi_d * sphi + psi_dd * cth * sphi -
                           psi_d * th_d * sth * sphi + psi_d * cth * cphi * phi_d,
                       -th_dd * sphi - th_d * phi_d * cphi + psi_dd * cth * cphi -
                           psi_d * th_d * sth * cphi - psi_d * cth * sphi * phi_d);
  out.velocity << v, omega;
  // d/dt (Rᵀ ẋ) = Rᵀ ẍ − ω × (Rᵀ ẋ).
  out.acceleration << r.transpose() * ddf.head<3>() - omega.cross(v), omega_dot;
  return out;
}

}  // namespace oversea
