#include "bodies/BodyState.hpp"

namespace oversea {

Vec13 pack_state(const BodyState& state) {
  Vec13 y;
  const Eigen::Quaterniond q = state.attitude.normalized();
  y.head<6>() = state.velocity;
  y.segment<3>(6) = state.position;
  y.tail<4>() << q.w(), q.x(), q.y(), q.z();
  return y;
}

Eigen::Quaterniond attitude_of(const Vec13& y) {
  return Eigen::Quaterniond(y(9), y(10), y(11), y(12)).normalized();
}

BodyState unpack_state(const Vec13& y, const Vec6& acceleration) {
  BodyState s;
  s.velocity = y.head<6>();
  s.position = y.segment<3>(6);
  s.attitude = attitude_of(y);
  s.acceleration = acceleration;
  return s;
}

}  // namespace oversea
