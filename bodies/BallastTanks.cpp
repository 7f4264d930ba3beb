#include "bodies/BallastTanks.hpp"

#include <algorithm>
#include <cmath>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {

void BallastTanksOptions::validate() const {
  dry.validate("ballast dry body");
  require_input(!tanks.empty(), "ballast: at least one tank is needed");
  for (std::size_t i = 0; i < tanks.size(); ++i) {
    const BallastTank& t = tanks[i];
    const std::string where = "ballast: tank " + std::to_string(i) + ": ";
    require_input(std::isfinite(t.volume) && t.volume > 0,
                  where + "volume must be positive [m³], got " + std::to_string(t.volume));
    require_input(std::isfinite(t.height) && t.height > 0,
                  where + "height must be positive [m], got " + std::to_string(t.height));
    require_input(t.centroid.allFinite(), where + "centroid must be finite");
    require_input(std::isfinite(t.initial_fill) && t.initial_fill >= 0 && t.initial_fill <= 1,
                  where + "initial_fill must be in [0, 1], got " + std::to_string(t.initial_fill));
  }
  require_input(
      std::isfinite(reservoir_air_mass) && reservoir_air_mass >= 0,
      "ballast: reservoir_air_mass must be >= 0 [kg], got " + std::to_string(reservoir_air_mass));
  require_input(
      std::isfinite(blowing_constant) && blowing_constant > 0,
      "ballast: blowing_constant must be positive [1/s], got " + std::to_string(blowing_constant));
  require_input(
      std::isfinite(air_temperature) && air_temperature > 0,
      "ballast: air_temperature must be positive [K], got " + std::to_string(air_temperature));
  require_input(
      std::isfinite(gas_constant) && gas_constant > 0,
      "ballast: gas_constant must be positive [J/(kg K)], got " + std::to_string(gas_constant));
  require_input(std::isfinite(atmospheric_pressure) && atmospheric_pressure >= 0,
                "ballast: atmospheric_pressure must be >= 0 [Pa], got " +
                    std::to_string(atmospheric_pressure));
  require_input(
      !std::isnan(blow_start_time) && blow_start_time > -std::numeric_limits<Real>::infinity(),
      "ballast: blow_start_time must be a time [s] or +inf (not blown)");
}

BallastTanks::BallastTanks(const BallastTanksOptions& options) : m_options(options) {
  m_options.validate();
  for (const BallastTank& t : m_options.tanks)
    m_total_volume += t.volume;
}

void BallastTanks::start_blowing(Real time) {
  require_input(std::isfinite(time), "ballast: blowing start time must be finite");
  m_options.blow_start_time = time;
}

void BallastTanks::update(Real time, Real depth, Real depth_rate, Real pitch, Real pitch_rate) {
  m_time = time;
  m_depth = depth;
  m_depth_rate = depth_rate;
  m_pitch = pitch;
  m_pitch_rate = pitch_rate;
}

void BallastTanks::update(Real time, const Vec3& position, const Vec3& inertial_velocity,
                          Real pitch, Real pitch_rate) {
  update(time, position.z(), inertial_velocity.z(), pitch, pitch_rate);
}

Real BallastTanks::delivered_air(Real time) const {
  const Real elapsed = time - m_options.blow_start_time;
  if (!(elapsed > 0))
    return 0;
  // −expm1 keeps the early, small deliveries accurate.
  return -m_options.reservoir_air_mass * std::expm1(-m_options.blowing_constant * elapsed);
}

Real BallastTanks::air_fraction(std::size_t i, Real time, Real depth, Real pitch) const {
  const BallastTanksOptions& o = m_options;
  const BallastTank& t = o.tanks.at(i);
  const Real air = delivered_air(time);
  if (air <= 0)
    return 0;
  const Real rho_g = o.dry.density * o.dry.gravity;
  const Real cos_pitch = std::max<Real>(std::cos(pitch), 0.05);
  const Real top =
      depth - t.centroid.x() * std::sin(pitch) + (t.centroid.z() - 0.5 * t.height) * cos_pitch;
  const Real a1 =
      -(o.atmospheric_pressure + rho_g * top) / (2 * rho_g * t.height * cos_pitch);  // A.10
  const Real a2 = air * o.gas_constant * o.air_temperature /
                  (rho_g * t.height * m_total_volume * cos_pitch);  // A.11
  // A.9 as a1 + √(a1² + a2) cancels when a1 ≪ 0 (deep tanks, little air):
  // a2 / (√(a1² + a2) − a1) is the same root without the cancellation.
  const Real root = std::sqrt(a1 * a1 + a2);
  const Real fraction = a1 < 0 ? a2 / (root - a1) : a1 + root;
  return std::clamp<Real>(fraction, 0, 1);
}

Real BallastTanks::water_mass(std::size_t i, Real time, Real depth, Real pitch) const {
  const BallastTank& t = m_options.tanks.at(i);
  const Real water = std::min(t.initial_fill, 1 - air_fraction(i, time, depth, pitch));
  return m_options.dry.density * t.volume * std::max<Real>(water, 0);
}

MassProperties BallastTanks::mass_properties(Real time, Real depth, Real pitch) const {
  MassProperties p = m_options.dry;
  Vec3 moment = p.mass * p.centre_of_gravity;
  for (std::size_t i = 0; i < m_options.tanks.size(); ++i) {
    const BallastTank& t = m_options.tanks[i];
    const Real m = water_mass(i, time, depth, pitch);
    if (m <= 0)
      continue;
    // Water fills the lower part of the prismatic tank: its centroid is half
    // the emptied height below the tank's centroid.
    const Real water_height_fraction = m / (m_options.dry.density * t.volume);
    Vec3 r = t.centroid;
    r.z() += 0.5 * t.height * (1 - water_height_fraction);
    p.mass += m;
    moment += m * r;
    p.inertia += m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  p.centre_of_gravity = moment / p.mass;
  return p;
}

MassProperties BallastTanks::mass_properties(Real time) const {
  const Real dt = time - m_time;
  return mass_properties(time, m_depth + dt * m_depth_rate, m_pitch + dt * m_pitch_rate);
}

MassSchedule BallastTanks::schedule() const {
  return [this](Real time) { return mass_properties(time); };
}

void BallastTanks::write_checkpoint(BinaryWriter& out) const {
  out.tag("ballast");
  for (Real v : {m_time, m_depth, m_depth_rate, m_pitch, m_pitch_rate})
    out.value(v);
}

void BallastTanks::read_checkpoint(BinaryReader& in) {
  in.expect_tag("ballast");
  for (Real* v : {&m_time, &m_depth, &m_depth_rate, &m_pitch, &m_pitch_rate})
    *v = in.value<Real>();
}

}  // namespace oversea
