#pragma once
// A component grid moving rigidly with a prescribed body motion (issue 5):
// the case's `motion:` section of a grid, and where the motion has carried
// the grid at a time. The body's reference point is `centre` and its axes
// are the inertial axes at t = 0, so the grid's placement at time t is
// D(t) ∘ T0 with D(t): x ↦ q(t) (x − c0) + c(t) and T0 its case transform.
//
//   motion:
//     type: harmonic                 # x(t) = c0 + a sin(2πft + φ), angle Θ sin(2πft + φr)
//     centre: [0, 0, 0]              # c0 [m], default the grid's translation
//     amplitude: [-0.8, 0, 0]        # a [m]
//     frequency: 0.2                 # f [Hz]
//     phase_deg: 0                   # φ
//     rotation_axis: [0, 0, 1]       # about the body's axis through c0
//     rotation_amplitude_deg: 0      # Θ
//     rotation_phase_deg: 0          # φr
//
//     type: constant-velocity        # straight line, or a steady turn
//     velocity: [1, 0, 0]            # [m/s] at t = 0, body axes = inertial axes then
//     angular_velocity_deg: [0, 0, 0]  # [deg/s]

#include <memory>

#include "bodies/PrescribedMotion.hpp"
#include "core/CaseSection.hpp"
#include "mesh/RigidTransform.hpp"

namespace oversea {

/// A grid's prescribed rigid motion.
struct GridMotion {
  std::string type;
  Vec3 centre = Vec3::Zero();  ///< c0, the body reference point at t = 0
  std::shared_ptr<const PrescribedMotion> motion;
  bool rotates = false;  ///< a rotation amplitude or angular velocity was given

  /// D(t): where the motion has carried points placed at t = 0.
  RigidTransform displacement(Real time) const;
  /// Inertial velocity at time t of the material point that was at x0 at t = 0.
  Vec3 point_velocity(const Vec3& x0, Real time) const;
};

/// Reads a grid's `motion:` section; `translation` is the grid's placement
/// (the default centre). Throws InputError naming file, line and key.
GridMotion read_grid_motion(const CaseSection& section, const Vec3& translation);

}  // namespace oversea
