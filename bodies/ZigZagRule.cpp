#include "bodies/ZigZagRule.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {

void ZigZagOptions::validate() const {
  require_input(std::isfinite(deflection) && deflection > 0,
                "zig-zag: deflection must be positive, got " + std::to_string(deflection));
  require_input(std::isfinite(switch_angle) && switch_angle > 0,
                "zig-zag: switch_angle must be positive, got " + std::to_string(switch_angle));
  require_input(std::isfinite(start_time), "zig-zag: start_time must be finite");
  require_input(plane_sign == 1 || plane_sign == -1,
                "zig-zag: plane_sign must be 1 or -1, got " + std::to_string(plane_sign));
}

ZigZagRule::ZigZagRule(const ZigZagOptions& options) : m_options(options) {
  m_options.validate();
}

Real ZigZagRule::update(Real time, Real angle) {
  if (time < m_options.start_time)
    return std::numeric_limits<Real>::quiet_NaN();
  if (m_direction * angle >= m_options.switch_angle) {
    m_direction = -m_direction;
    m_switch_times.push_back(time);
  }
  return m_direction * m_options.plane_sign * m_options.deflection;
}

void ZigZagRule::write_checkpoint(BinaryWriter& out) const {
  out.value(m_direction);
  out.vector(m_switch_times);
}

void ZigZagRule::read_checkpoint(BinaryReader& in) {
  m_direction = in.value<Real>();
  m_switch_times = in.vector<Real>();
}

}  // namespace oversea
