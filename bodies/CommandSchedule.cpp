#include "bodies/CommandSchedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace oversea {

CommandSchedule::CommandSchedule(Real initial, std::vector<CommandTag> tags) : m_initial(initial) {
  require_input(std::isfinite(initial), "command schedule: initial value must be finite");
  for (const CommandTag& t : tags)
    add(t.time, t.value);
}

void CommandSchedule::add(Real time, Real value) {
  require_input(std::isfinite(time) && std::isfinite(value),
                "command schedule: tag time and value must be finite, got " +
                    std::to_string(value) + " at t = " + std::to_string(time) + " s");
  if (!m_tags.empty() && !(time > m_tags.back().time))
    throw InputError(
        "command schedule: tag times must increase strictly; t = " + std::to_string(time) +
        " s follows t = " + std::to_string(m_tags.back().time) + " s");
  m_tags.push_back({time, value});
}

namespace {

// First tag strictly after `time`.
std::vector<CommandTag>::const_iterator after(const std::vector<CommandTag>& tags, Real time) {
  return std::upper_bound(tags.begin(), tags.end(), time,
                          [](Real t, const CommandTag& tag) { return t < tag.time; });
}

}  // namespace

Real CommandSchedule::value_at(Real time) const {
  const auto it = after(m_tags, time);
  return it == m_tags.begin() ? m_initial : std::prev(it)->value;
}

Real CommandSchedule::last_change(Real time) const {
  const auto it = after(m_tags, time);
  return it == m_tags.begin() ? -std::numeric_limits<Real>::infinity() : std::prev(it)->time;
}

Real CommandSchedule::next_change(Real time) const {
  const auto it = after(m_tags, time);
  return it == m_tags.end() ? std::numeric_limits<Real>::infinity() : it->time;
}

}  // namespace oversea
