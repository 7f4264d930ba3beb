#pragma once
// Straight-line motion whose speed ramps between two values at constant
// acceleration, over a given time or distance (tanker runs, seed ch. 3.5).

#include <limits>

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// Parameters of a speed ramp. Give exactly one of duration and distance.
struct SpeedRampOptions {
  Vec3 start_position = Vec3::Zero();  ///< body origin at `start_time` [m], inertial
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< fixed; course = body x
  Real start_time = 0;                                           ///< when the ramp starts [s]
  Real initial_speed = 0;                                        ///< u before the ramp [m/s]
  Real final_speed = 0;                                          ///< u after the ramp [m/s]
  Real duration = std::numeric_limits<Real>::quiet_NaN();        ///< ramp time [s], or
  Real distance = std::numeric_limits<Real>::quiet_NaN();  ///< distance run during the ramp [m]
};

/// u = u0 before start_time, u0 + a(t − t0) during the ramp, u1 after; v = w =
/// 0, attitude fixed, so the course is the body x axis.
class SpeedRampMotion : public PrescribedMotion {
 public:
  /// InputError unless exactly one of duration/distance is given and positive,
  /// and a distance ramp has u0 + u1 > 0 (it sets duration = 2 D / (u0 + u1)).
  explicit SpeedRampMotion(const SpeedRampOptions& options);
  BodyState state_at(Real time) const override;
  /// Ramp duration [s] (given or from the distance).
  Real duration() const { return m_duration; }

 private:
  SpeedRampOptions m_options;
  Real m_duration;
};

}  // namespace oversea
