#include "bodies/BodyTrajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace oversea {
namespace {

bool same_time(Real a, Real b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

BodyTrajectory::BodyTrajectory(Real time, const BodyState& state)
    : m_times{time}, m_states{state} {}

void BodyTrajectory::set_iterate(Real time, const BodyState& state) {
  if (!(time > m_times.back()) || same_time(time, m_times.back())) {
    throw std::logic_error("BodyTrajectory::set_iterate: t = " + std::to_string(time) +
                           " is not after the last level, t = " + std::to_string(m_times.back()));
  }
  m_has_iterate = true;
  m_iterate_time = time;
  m_iterate = state;
}

void BodyTrajectory::accept_iterate() {
  if (!m_has_iterate)
    throw std::logic_error("BodyTrajectory::accept_iterate: no iterate");
  m_times.push_back(m_iterate_time);
  m_states.push_back(m_iterate);
  m_has_iterate = false;
}

void BodyTrajectory::resume(Real time, const BodyState& state) {
  if (!(time > m_times.front()) || same_time(time, m_times.front())) {
    throw std::logic_error("BodyTrajectory::resume: t = " + std::to_string(time) +
                           " is not after the first level, t = " + std::to_string(m_times.front()));
  }
  m_times.resize(1);
  m_states.resize(1);
  m_times.push_back(time);
  m_states.push_back(state);
  m_has_iterate = false;
}

BodyState BodyTrajectory::state_at(Real time) const {
  if (m_has_iterate && same_time(time, m_iterate_time))
    return m_iterate;
  // Levels are in time order; the recent ones are asked for most.
  for (std::size_t k = m_times.size(); k-- > 0;) {
    if (same_time(time, m_times[k]))
      return m_states[k];
    if (m_times[k] < time)
      break;
  }
  throw std::out_of_range("BodyTrajectory: no state at t = " + std::to_string(time) +
                          " s (levels up to " + std::to_string(m_times.back()) + " s)");
}

}  // namespace oversea
