#include "bodies/Attitude.hpp"

#include <cmath>

namespace oversea {

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& angles) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angles.yaw, Vec3::UnitZ()) *
                            Eigen::AngleAxisd(angles.pitch, Vec3::UnitY()) *
                            Eigen::AngleAxisd(angles.roll, Vec3::UnitX()));
}

EulerAngles euler_from_quaternion(const Eigen::Quaterniond& attitude) {
  const Mat3 r = attitude.normalized().toRotationMatrix();
  // R(2,0) = −sin θ; R(0,0), R(1,0) = cos θ (cos ψ, sin ψ). atan2 on both keeps
  // θ accurate near ±90°, where asin(−R(2,0)) loses half its digits.
  const Real cos_pitch = std::hypot(r(0, 0), r(1, 0));
  EulerAngles e;
  e.pitch = std::atan2(-r(2, 0), cos_pitch);
  // Below this cos θ the yaw and roll are individually lost in round-off
  // (their error grows like 1e-16 / cos θ); only their combination is defined.
  constexpr Real gimbal_lock = 1e-10;
  if (cos_pitch > gimbal_lock) {
    e.yaw = std::atan2(r(1, 0), r(0, 0));
    e.roll = std::atan2(r(2, 1), r(2, 2));
  } else {
    // With φ = 0, R = Rz(ψ) Ry(±90°): R(0,1) = −sin ψ, R(1,1) = cos ψ.
    e.yaw = std::atan2(-r(0, 1), r(1, 1));
    e.roll = 0;
  }
  return e;
}

Real rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.normalized().conjugate() * b.normalized();
  // atan2 form: accurate for tiny angles, where acos(w) is not.
  return 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

EulerAngles euler_rates(const EulerAngles& angles, const Vec3& body_rates) {
  const Real p = body_rates.x(), q = body_rates.y(), r = body_rates.z();
  const Real sphi = std::sin(angles.roll), cphi = std::cos(angles.roll);
  const Real ctheta = std::cos(angles.pitch);
  const Real a = r * cphi + q * sphi;
  EulerAngles rates;
  rates.roll = p + a * std::tan(angles.pitch);  // 2.2d
  rates.pitch = q * cphi - r * sphi;            // 2.2e
  rates.yaw = a / ctheta;                       // 2.2f
  return rates;
}

Vec3 body_rates_from_euler_rates(const EulerAngles& angles, const EulerAngles& rates) {
  const Real sphi = std::sin(angles.roll), cphi = std::cos(angles.roll);
  const Real stheta = std::sin(angles.pitch), ctheta = std::cos(angles.pitch);
  return {rates.roll - rates.yaw * stheta, rates.pitch * cphi + rates.yaw * ctheta * sphi,
          -rates.pitch * sphi + rates.yaw * ctheta * cphi};
}

}  // namespace oversea
