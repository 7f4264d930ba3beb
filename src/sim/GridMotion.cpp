#include "sim/GridMotion.hpp"

#include <numbers>

#include "bodies/ConstantVelocityMotion.hpp"
#include "bodies/HarmonicMotion.hpp"
#include "core/Error.hpp"

namespace oversea {

RigidTransform GridMotion::displacement(Real time) const {
  const BodyState s = motion->state_at(time);
  const BodyState s0 = motion->state_at(0.0);
  RigidTransform d;
  d.rotation = (s.attitude * s0.attitude.conjugate()).normalized();
  d.translation = s.position - d.rotation * s0.position;
  return d;
}

Vec3 GridMotion::point_velocity(const Vec3& x0, Real time) const {
  const BodyState s = motion->state_at(time);
  const Vec3 x = displacement(time).apply_to_point(x0);
  const Vec3 omega = s.attitude * Vec3(s.velocity.tail<3>());
  return s.inertial_velocity() + omega.cross(x - s.position);
}

GridMotion read_grid_motion(const CaseSection& m, const Vec3& translation) {
  const Real deg = std::numbers::pi / 180.0;
  GridMotion out;
  out.type = m.choice("type", {"harmonic", "constant-velocity"});
  out.centre = m.optional<Vec3>("centre", translation);
  BodyState start;
  start.position = out.centre;
  if (out.type == "harmonic") {
    HarmonicMotionSpec spec;
    spec.mean = start;
    spec.amplitude = m.optional<Vec3>("amplitude", Vec3::Zero());
    spec.frequency = m.required<double>("frequency", Range::positive());
    spec.phase = m.optional<double>("phase_deg", 0.0, Range::between(-360, 360)) * deg;
    spec.rotation_axis = m.optional<Vec3>("rotation_axis", Vec3::UnitZ());
    spec.rotation_amplitude =
        m.optional<double>("rotation_amplitude_deg", 0.0, Range::between(-180, 180)) * deg;
    spec.rotation_phase =
        m.optional<double>("rotation_phase_deg", 0.0, Range::between(-360, 360)) * deg;
    if (spec.rotation_amplitude != 0 && spec.rotation_axis.norm() == 0) {
      throw InputError(m.where("rotation_axis") + ": " + m.path() +
                       ".rotation_axis: must not be zero when the grid rotates");
    }
    out.rotates = spec.rotation_amplitude != 0;
    out.motion = std::make_shared<HarmonicMotion>(spec);
  } else {
    start.velocity << m.required<Vec3>("velocity"),
        m.optional<Vec3>("angular_velocity_deg", Vec3::Zero()) * deg;
    out.rotates = start.velocity.tail<3>().norm() > 0;
    out.motion = std::make_shared<ConstantVelocityMotion>(0.0, start);
  }
  m.finish();
  return out;
}

}  // namespace oversea
