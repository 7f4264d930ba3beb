#pragma once
// Motion interpolated from a table of poses (e.g. a measured or planned path).

#include <vector>

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// One row of a trajectory table.
struct TrajectorySample {
  Real time = 0;                 ///< [s]
  Vec3 position = Vec3::Zero();  ///< body origin, inertial axes [m]
  EulerAngles angles;            ///< ψ, θ, φ [rad]; continuous (unwrapped) along the table
};

/// Piecewise-cubic Hermite interpolation of position and Euler angles with
/// three-point slopes (exact for quadratic motion), so position and velocity
/// are continuous and the acceleration piecewise linear. Body rates come from
/// the Euler rates (inverse of seed 2.2d–f), which is fine away from θ = ±90°.
class TabulatedMotion : public PrescribedMotion {
 public:
  /// InputError unless there are ≥ 2 samples, finite, with strictly
  /// increasing times.
  explicit TabulatedMotion(std::vector<TrajectorySample> samples);
  /// InputError outside the table's time range (no extrapolation).
  BodyState state_at(Real time) const override;
  /// First and last time of the table [s].
  Real start_time() const { return m_times.front(); }
  Real end_time() const { return m_times.back(); }

 private:
  using Channels = Eigen::Matrix<Real, 6, 1>;  // x0 y0 z0 ψ θ φ
  std::vector<Real> m_times;
  std::vector<Channels> m_values;
  std::vector<Channels> m_slopes;
};

}  // namespace oversea
