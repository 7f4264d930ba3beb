#include "bodies/FlowAngles.hpp"

#include <cmath>

namespace oversea {

FlowAngles flow_angles(const Vec6& velocity) {
  const Real v = velocity(1), w = velocity(2);
  FlowAngles a;
  a.incidence = std::atan2(std::hypot(v, w), velocity(0));
  a.orientation = v == 0 && w == 0 ? 0 : std::atan2(-v, -w);
  return a;
}

Vec6 translation_direction(Real incidence, Real orientation) {
  const Real c = std::sin(incidence);
  Vec6 out = Vec6::Zero();
  out(0) = std::cos(incidence);
  out(1) = -c * std::sin(orientation);
  out(2) = -c * std::cos(orientation);
  return out;
}

}  // namespace oversea
