#include "bodies/ControlSurfaceLoads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace oversea {

namespace {

void require_finite(Real value, const char* name) {
  require_input(std::isfinite(value), std::string("control surfaces: ") + name +
                                          " must be finite, got " + std::to_string(value));
}

void require_angle(Real value, const char* name) {
  require_input(std::isfinite(value) && value > 0 && value <= std::numbers::pi / 2,
                std::string("control surfaces: ") + name + " must be in (0, pi/2] rad, got " +
                    std::to_string(value));
}

void require_drag(Real value, const char* name) {
  require_finite(value, name);
  require_input(value <= 0, std::string("control surfaces: ") + name +
                                " is a drag coefficient and must be <= 0, got " +
                                std::to_string(value));
}

}  // namespace

void ControlSurfaceOptions::validate() const {
  require_input(
      std::isfinite(density) && density > 0,
      "control surfaces: density must be positive [kg/m³], got " + std::to_string(density));
  require_input(std::isfinite(length) && length > 0,
                "control surfaces: length must be positive [m], got " + std::to_string(length));
  require_finite(Z_deltas, "Z_deltas");
  require_finite(M_deltas, "M_deltas");
  require_finite(Y_deltar, "Y_deltar");
  require_finite(N_deltar, "N_deltar");
  require_finite(Z_deltab, "Z_deltab");
  require_finite(M_deltab, "M_deltab");
  require_drag(X_deltas_deltas, "X_deltas_deltas");
  require_drag(X_deltar_deltar, "X_deltar_deltar");
  require_drag(X_deltab_deltab, "X_deltab_deltab");
  require_angle(stern_plane_limit, "stern_plane_limit");
  require_angle(rudder_limit, "rudder_limit");
  require_angle(bow_plane_limit, "bow_plane_limit");
  require_angle(stall_angle, "stall_angle");
}

ControlSurfaceLoads::ControlSurfaceLoads(const ControlSurfaceOptions& options)
    : m_options(options) {
  m_options.validate();
}

ControlDeflections ControlSurfaceLoads::clipped(const ControlDeflections& d) const {
  return {std::clamp(d.stern_planes, -m_options.stern_plane_limit, m_options.stern_plane_limit),
          std::clamp(d.rudder, -m_options.rudder_limit, m_options.rudder_limit),
          std::clamp(d.bow_planes, -m_options.bow_plane_limit, m_options.bow_plane_limit)};
}

Vec6 ControlSurfaceLoads::load(const Vec6& velocity, const ControlDeflections& deflections) const {
  const ControlSurfaceOptions& o = m_options;
  const ControlDeflections d = clipped(deflections);
  const Real stall = o.stall_angle;
  const auto lift_angle = [stall](Real delta) { return std::clamp(delta, -stall, stall); };
  const Real ds = lift_angle(d.stern_planes), dr = lift_angle(d.rudder),
             db = lift_angle(d.bow_planes);
  const Real u = velocity(0);
  const Real q2 = 0.5 * o.density * o.length * o.length * u * u;  // ½ρL²u²
  const Real l = o.length;
  Vec6 f = Vec6::Zero();
  f(0) = q2 * (o.X_deltas_deltas * d.stern_planes * d.stern_planes +
               o.X_deltar_deltar * d.rudder * d.rudder +
               o.X_deltab_deltab * d.bow_planes * d.bow_planes);  // A.3
  f(1) = q2 * o.Y_deltar * dr;
  f(2) = q2 * (o.Z_deltas * ds + o.Z_deltab * db);      // A.1
  f(4) = q2 * l * (o.M_deltas * ds + o.M_deltab * db);  // A.2
  f(5) = q2 * l * o.N_deltar * dr;
  return f;
}

}  // namespace oversea
