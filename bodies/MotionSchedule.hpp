#pragma once
// Whether a body is prescribed or free at a given time.

#include <limits>
#include <memory>

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// Prescribed or integrated from the equations of motion.
enum class MotionMode { prescribed, free };

/// A body follows `motion` for t ≤ release_time and is free after it (hold
/// then release); always free without a motion, never released with
/// release_time = +∞. A step is prescribed if its END time is ≤ release_time,
/// so the first free step starts from the prescribed state at release.
class MotionSchedule {
 public:
  /// Always free.
  MotionSchedule() = default;
  /// Always free.
  static MotionSchedule free() { return {}; }
  /// Always prescribed by `motion`.
  static MotionSchedule prescribed(std::shared_ptr<const PrescribedMotion> motion);
  /// Prescribed by `motion` until `release_time` [s], then free.
  static MotionSchedule hold_then_release(std::shared_ptr<const PrescribedMotion> motion,
                                          Real release_time);

  /// Mode at `time`.
  MotionMode mode(Real time) const {
    return m_motion && time <= m_release_time ? MotionMode::prescribed : MotionMode::free;
  }
  /// The prescribed motion (null if always free).
  const PrescribedMotion* motion() const { return m_motion.get(); }
  /// Release time [s] (+∞: never released).
  Real release_time() const { return m_release_time; }

 private:
  MotionSchedule(std::shared_ptr<const PrescribedMotion> motion, Real release_time);
  std::shared_ptr<const PrescribedMotion> m_motion;
  Real m_release_time = std::numeric_limits<Real>::infinity();
};

}  // namespace oversea
