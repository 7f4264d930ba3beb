#include "bodies/ActuatedCommand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {

ActuatedCommand::ActuatedCommand(const ActuatorOptions& actuator, const CommandSchedule& schedule,
                                 Real start_time)
    : m_start_time(start_time) {
  require_input(std::isfinite(start_time), "actuated command: start time must be finite");
  // The value in force just before the start: the last tag before it, or the
  // schedule's initial value.
  Real before = schedule.value_at(-std::numeric_limits<Real>::infinity());
  for (const CommandTag& t : schedule.tags())
    if (t.time < start_time)
      before = t.value;
  Actuator a(actuator, before, start_time);
  m_times.push_back(start_time);
  m_phases.push_back(a);
  for (const CommandTag& t : schedule.tags()) {
    if (t.time < start_time)
      continue;
    a.command(t.time, t.value);
    m_times.push_back(t.time);
    m_phases.push_back(a);
  }
}

void ActuatedCommand::command(Real time, Real value) {
  require_input(std::isfinite(time) && std::isfinite(value),
                "actuated command: a command needs a finite time and value");
  if (!(time >= m_times.back())) {
    throw InputError("actuated command: a command at t = " + std::to_string(time) +
                     " s is before the last one at " + std::to_string(m_times.back()) + " s");
  }
  if (value == m_phases.back().target())
    return;
  Actuator a = m_phases.back();
  a.command(time, value);
  m_times.push_back(time);
  m_phases.push_back(a);
}

const Actuator& ActuatedCommand::at(Real time) const {
  // Checked before the message is built: this runs several times a load.
  if (!(time >= m_start_time)) {
    throw InputError("actuated command: t = " + std::to_string(time) +
                     " s is before the start at t = " + std::to_string(m_start_time) + " s");
  }
  const auto it = std::upper_bound(m_times.begin(), m_times.end(), time);
  return m_phases[static_cast<std::size_t>(it - m_times.begin()) - 1];
}

Real ActuatedCommand::value(Real time) const {
  return at(time).value(time);
}

Real ActuatedCommand::rate(Real time) const {
  return at(time).rate(time);
}

void ActuatedCommand::write_checkpoint(BinaryWriter& out) const {
  out.tag("actuated-command");
  out.value(m_start_time);
  out.vector(m_times);
  for (const Actuator& a : m_phases)
    a.write_checkpoint(out);
}

void ActuatedCommand::read_checkpoint(BinaryReader& in) {
  in.expect_tag("actuated-command");
  m_start_time = in.value<Real>();
  m_times = in.vector<Real>();
  const Actuator model = m_phases.front();
  m_phases.assign(m_times.size(), model);
  for (Actuator& a : m_phases)
    a.read_checkpoint(in);
}

}  // namespace oversea
