#include "bodies/FrameRelativeMotion.hpp"

#include <stdexcept>

namespace oversea {

FrameRelativeMotion::FrameRelativeMotion(std::shared_ptr<const PrescribedMotion> body,
                                         std::shared_ptr<const PrescribedMotion> frame)
    : m_body(std::move(body)), m_frame(std::move(frame)) {
  if (!m_body || !m_frame)
    throw std::logic_error("FrameRelativeMotion: a body and a frame motion are required");
}

BodyState FrameRelativeMotion::state_at(Real time) const {
  BodyState s = m_body->state_at(time);
  const BodyState f = m_frame->state_at(time), f0 = m_frame->state_at(0.0);
  s.position -= f.position - f0.position;
  const Eigen::Quaterniond to_body = s.attitude.normalized().conjugate();
  const Vec3 frame_velocity = f.inertial_velocity();
  const Vec3 frame_acceleration = f.attitude.normalized() * Vec3(f.acceleration.head<3>());
  s.velocity.head<3>() -= to_body * frame_velocity;
  s.acceleration.head<3>() -= to_body * frame_acceleration;
  return s;
}

}  // namespace oversea
