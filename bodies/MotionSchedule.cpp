#include "bodies/MotionSchedule.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace oversea {

MotionSchedule::MotionSchedule(std::shared_ptr<const PrescribedMotion> motion, Real release_time)
    : m_motion(std::move(motion)), m_release_time(release_time) {
  require_input(m_motion != nullptr, "motion schedule: a prescribed phase needs a motion");
  require_input(!std::isnan(release_time), "motion schedule: release time must be a number");
}

MotionSchedule MotionSchedule::prescribed(std::shared_ptr<const PrescribedMotion> motion) {
  return MotionSchedule(std::move(motion), std::numeric_limits<Real>::infinity());
}

MotionSchedule MotionSchedule::hold_then_release(std::shared_ptr<const PrescribedMotion> motion,
                                                 Real release_time) {
  require_input(
      std::isfinite(release_time),
      "motion schedule: release time must be finite [s], got " + std::to_string(release_time));
  return MotionSchedule(std::move(motion), release_time);
}

}  // namespace oversea
